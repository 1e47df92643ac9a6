#include "grasp/report.h"

#include "htkio/base/strings.h"

namespace ghtk::grasp {

const std::vector<double>& paper_single_user() {
  static const std::vector<double> v = {92.2, 88.7, 85.7, 76.8};
  return v;
}
const std::vector<double>& paper_multi_user() {
  static const std::vector<double> v = {91.1, 89.9, 90.5, 92.2};
  return v;
}

void attach_paper_figures(std::vector<AccuracyRow>& rows, const std::vector<double>& paper,
                          std::optional<double> total) {
  size_t user = 0;
  for (AccuracyRow& row : rows) {
    if (row.name == "total") row.paper = total;
    else if (user < paper.size()) row.paper = paper[user++];
  }
}

namespace {

std::string paper_text(const AccuracyRow& row) {
  return row.paper ? strf("%6.1f", *row.paper) : std::string("     -");
}

std::string difference_text(const AccuracyRow& row) {
  return row.paper ? strf("%+6.2f", row.ours.accuracy - *row.paper) : std::string("     -");
}

std::string accuracy_table_text(const std::string& title, const std::vector<AccuracyRow>& rows) {
  std::string t = title + "\n";
  t += strf("  %-10s %8s %8s %7s   %s\n", "test set", "ours", "paper", "diff", "HResults [H D S I N]");
  for (const AccuracyRow& r : rows)
    t += strf("  %-10s %7.2f%% %s%% %s   [H=%d, D=%d, S=%d, I=%d, N=%d]\n", r.name.c_str(),
              r.ours.accuracy, paper_text(r).c_str(), difference_text(r).c_str(), r.ours.hits,
              r.ours.deletions, r.ours.substitutions, r.ours.insertions, r.ours.total);
  return t;
}

std::string accuracy_table_html(const std::string& title, const std::vector<AccuracyRow>& rows) {
  std::string h = "<h2>" + xml_escape(title) + "</h2>\n<table>\n<tr><th>test set</th>"
                  "<th>word accuracy (ours)</th><th>paper</th><th>difference</th><th>%Corr</th>"
                  "<th>H</th><th>D</th><th>S</th><th>I</th><th>N</th></tr>\n";
  for (const AccuracyRow& r : rows)
    h += strf("<tr><td>%s</td><td>%.2f %%</td><td>%s</td><td>%s</td><td>%.2f %%</td><td>%d</td>"
              "<td>%d</td><td>%d</td><td>%d</td><td>%d</td></tr>\n",
              xml_escape(r.name).c_str(), r.ours.accuracy,
              r.paper ? strf("%.1f %%", *r.paper).c_str() : "-",
              r.paper ? strf("%+.2f", r.ours.accuracy - *r.paper).c_str() : "-", r.ours.correct,
              r.ours.hits, r.ours.deletions, r.ours.substitutions, r.ours.insertions, r.ours.total);
  return h + "</table>\n";
}

std::string nbest_html(const Report& r) {
  std::string h = "<h2>N-best lists and word lattices (multi-user system, 33 features)</h2>\n";
  if (r.nbest) {
    const WordResults& w = r.nbest->ours;
    h += strf("<p>%s: word accuracy %.2f %% (%%Corr %.2f %%; H=%d, D=%d, S=%d, I=%d, N=%d)",
              xml_escape(r.nbest->name).c_str(), w.accuracy, w.correct, w.hits, w.deletions,
              w.substitutions, w.insertions, w.total);
    for (const AccuracyRow& m : r.multi_user)
      if (m.name == "total") h += strf(", against %.2f %% for the best transcription alone", m.ours.accuracy);
    h += ": what a second pass choosing among them could gain at most.</p>\n";
  }
  if (r.lattices && r.lattices->lattices > 0) {
    const LatticeSummary& l = *r.lattices;
    h += strf("<p>Word lattices: %d (one per test demonstration), on average %.0f nodes and %.0f "
              "arcs each (HVite -n 4 -z lat).</p>\n",
              l.lattices, double(l.nodes) / l.lattices, double(l.arcs) / l.lattices);
  }
  return h;
}

// The demonstrations' figures, one shown at a time, chosen from a list
// (every figure stays in the page, so it reads without scripts too).
std::string gallery_html(const std::vector<std::pair<std::string, std::string>>& demos) {
  std::string h = "<h2>Test demonstrations (Figs. 7 and 8)</h2>\n<p><label>Demonstration: <select "
                  "onchange=\"for (const f of document.querySelectorAll('figure.demo')) "
                  "f.hidden = f.id !== this.value\">\n";
  for (size_t i = 0; i < demos.size(); ++i)
    h += strf("<option value=\"demo%zu\">%s</option>\n", i, xml_escape(demos[i].first).c_str());
  h += "</select></label></p>\n";
  for (size_t i = 0; i < demos.size(); ++i)
    h += strf("<figure class=\"demo\" id=\"demo%zu\"%s>\n", i, i ? " hidden" : "") + demos[i].second +
         "<figcaption>" + xml_escape(demos[i].first) + "</figcaption>\n</figure>\n";
  return h;
}

const char* kTable2 = "Table 2: single-user systems (trained and tested on one user), word accuracy";
const char* kTable3 = "Table 3: multi-user system (trained on all users), word accuracy per test user";
const char* kTableSeg =
    "Segmentation study (Figs. 7, 8): multi-user system on three feature sets";

}  // namespace

std::string tables_text(const Report& r) {
  std::string t;
  if (!r.single_user.empty()) t += accuracy_table_text(kTable2, r.single_user) + "\n";
  if (!r.multi_user.empty()) t += accuracy_table_text(kTable3, r.multi_user) + "\n";
  if (!r.segmentation.empty()) {
    t += std::string(kTableSeg) + "\n";
    t += strf("  %-28s %9s %9s %15s %15s %10s %9s\n", "features", "word acc", "frame acc",
              "start: mean |.|", "end: mean |.|", "separated", "gap GARB");
    for (const SegmentationRow& s : r.segmentation)
      t += strf("  %-28s %8.2f%% %8.2f%% %+5.0f %4.0f ms %+5.0f %4.0f ms %9.1f%% %8.1f%%\n",
                s.name.c_str(), s.words.accuracy, s.seg.frame_accuracy(),
                s.seg.start_offset_ms(), s.seg.start_error_ms(), s.seg.end_offset_ms(),
                s.seg.end_error_ms(), s.seg.separated_percent(), s.seg.gap_garbage_percent());
    t += "  (start/end: recognised minus reference grasp boundary, mean (negative: too\n"
         "   soon) and mean absolute; separated: grasp-release groups whose following\n"
         "   silence is recognised as silence; gap GARB: share of the silences between\n"
         "   groups recognised as garbage)\n";
  }
  return t;
}

std::string report_html(const Report& r) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>GraspHTK: continuous grasp recognition</title>\n<style>\n"
      "body { font-family: sans-serif; max-width: 1150px; margin: 2em auto; color: #222; }\n"
      "table { border-collapse: collapse; margin: 0.5em 0 1.5em; }\n"
      "td, th { border: 1px solid #bbb; padding: 3px 10px; text-align: right; }\n"
      "td:first-child, th:first-child { text-align: left; }\n"
      "figure { margin: 1em 0 2em; } figcaption { font-size: 0.9em; color: #555; }\n"
      "</style>\n</head>\n<body>\n"
      "<h1>Continuous grasp recognition with HMMs (Bernardin et al.), reproduced with GraspHTK</h1>\n"
      "<p>Simulated glove and tactile recordings, HTK-style training (HCompV, HInit, HRest, HERest) "
      "and decoding (HVite) under the task grammar; word accuracy is HResults' Acc. The paper's "
      "published figures are shown beside ours.</p>\n";
  if (!r.run.empty()) {
    h += "<h2>This run</h2>\n<table>\n";
    for (const auto& [key, value] : r.run)
      h += "<tr><td>" + xml_escape(key) + "</td><td>" + xml_escape(value) + "</td></tr>\n";
    h += "</table>\n";
  }
  if (!r.single_user.empty()) h += accuracy_table_html(kTable2, r.single_user);
  if (!r.multi_user.empty()) h += accuracy_table_html(kTable3, r.multi_user);
  if (!r.segmentation.empty()) {
    h += "<h2>" + xml_escape(kTableSeg) + "</h2>\n<table>\n<tr><th>features</th><th>word accuracy</th>"
         "<th>frame labelling accuracy</th><th>grasp start: mean</th><th>mean |.|</th>"
         "<th>grasp end: mean</th><th>mean |.|</th><th>groups separated by silence</th>"
         "<th>gaps recognised as garbage</th></tr>\n";
    for (const SegmentationRow& s : r.segmentation)
      h += strf("<tr><td>%s</td><td>%.2f %%</td><td>%.2f %%</td><td>%+.0f ms</td><td>%.0f ms</td>"
                "<td>%+.0f ms</td><td>%.0f ms</td><td>%.1f %%</td><td>%.1f %%</td></tr>\n",
                xml_escape(s.name).c_str(), s.words.accuracy, s.seg.frame_accuracy(),
                s.seg.start_offset_ms(), s.seg.start_error_ms(), s.seg.end_offset_ms(),
                s.seg.end_error_ms(), s.seg.separated_percent(), s.seg.gap_garbage_percent());
    h += "</table>\n<p>Boundary errors: the start (end) of the recognised grasp overlapping a "
         "reference grasp most minus the reference's, as a mean (negative: too soon) and as a "
         "mean absolute difference. Separated: share of reference grasp-release groups whose "
         "following silence is at least half recognised as silence. Gaps recognised as garbage: "
         "share of the frames of the silences between groups recognised as GARB.</p>\n";
  }
  if (r.nbest || r.lattices) h += nbest_html(r);
  if (!r.demonstrations.empty()) h += gallery_html(r.demonstrations);
  for (const auto& [caption, svg] : r.figures)
    h += "<figure>\n" + svg + "<figcaption>" + xml_escape(caption) + "</figcaption>\n</figure>\n";
  return h + "</body>\n</html>\n";
}

}  // namespace ghtk::grasp
