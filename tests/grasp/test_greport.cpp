#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "grasp/figures.h"
#include "grasp/mlf_scoring.h"
#include "grasp/report.h"
#include "grasp/results_text.h"
#include "grasp/segment_errors.h"
#include "grasp/segmentation.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::grasp;

namespace {
// Minimal XML well-formedness: every element closed in order, quotes
// balanced inside tags, no stray '<' or '&' in text.
bool well_formed(const std::string& x, std::string* why) {
  std::vector<std::string> stack;
  size_t i = 0;
  while (i < x.size()) {
    if (x[i] == '&') {
      size_t semi = x.find(';', i);
      if (semi == std::string::npos || semi - i > 6) return *why = "bad entity", false;
      i = semi + 1;
      continue;
    }
    if (x[i] != '<') { ++i; continue; }
    size_t end = i + 1;
    bool quoted = false;
    while (end < x.size() && (quoted || x[end] != '>')) quoted ^= x[end++] == '"';
    if (end == x.size()) return *why = "unterminated tag", false;
    std::string tag = x.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag[0] == '!' || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return *why = "mismatched </" + tag, false;
      stack.pop_back();
    } else if (tag.back() != '/') {
      std::string name = tag.substr(0, tag.find_first_of(" \n"));
      if (name != "meta") stack.push_back(name);
    }
  }
  if (!stack.empty()) return *why = "unclosed <" + stack.back(), false;
  return true;
}
std::vector<Segment> segs(std::vector<Segment> s) { return s; }
}  // namespace

TEST(GReportMetrics, HandMadeSegmentation) {
  auto ref = segs({{0, 10, "SIL"}, {10, 30, "PoS"}, {30, 40, "REL"}, {40, 50, "SIL"}});
  auto rec = segs({{0, 12, "SIL"}, {12, 28, "Lat"}, {28, 42, "REL"}, {42, 50, "SIL"}});
  SegmentationScore s = score_segmentation(ref, rec);
  EXPECT_EQ(s.frames, 50);
  EXPECT_EQ(s.frames_correct, 10 + 0 + 10 + 8);
  EXPECT_DOUBLE_EQ(s.frame_accuracy(), 56.0);
  EXPECT_EQ(s.grasps_matched, 1);  // any grasp class counts for the boundaries
  EXPECT_DOUBLE_EQ(s.start_error_ms(), 20.0);
  EXPECT_DOUBLE_EQ(s.end_error_ms(), 20.0);
  EXPECT_DOUBLE_EQ(s.start_offset_ms(), 20.0);  // starts 2 frames late
  EXPECT_DOUBLE_EQ(s.end_offset_ms(), -20.0);   // ends 2 frames early
  EXPECT_EQ(s.groups, 1);
  EXPECT_EQ(s.groups_separated, 1);
  EXPECT_EQ(s.gap_frames, 0);  // the first and last silences are no gaps
}

TEST(GReportMetrics, MergedGroupsAndMissedGrasps) {
  // Two groups; the recogniser runs them together (its silence covers only
  // 2 of the 10 frames of the reference silence) and misses the second grasp.
  auto ref = segs({{0, 10, "SIL"}, {10, 30, "Tip"}, {30, 40, "REL"}, {40, 50, "SIL"},
                   {50, 70, "PE"}, {70, 80, "REL"}, {80, 90, "SIL"}});
  auto rec = segs({{0, 10, "SIL"}, {10, 34, "Tip"}, {34, 40, "REL"}, {40, 42, "SIL"},
                   {42, 80, "GARB"}, {80, 90, "SIL"}});
  SegmentationScore s = score_segmentation(ref, rec);
  EXPECT_EQ(s.grasps, 2);
  EXPECT_EQ(s.grasps_matched, 1);
  EXPECT_DOUBLE_EQ(s.start_error_ms(), 0.0);
  EXPECT_DOUBLE_EQ(s.end_error_ms(), 40.0);
  EXPECT_DOUBLE_EQ(s.end_offset_ms(), 40.0);
  EXPECT_EQ(s.groups, 2);
  EXPECT_EQ(s.groups_separated, 1);
  EXPECT_DOUBLE_EQ(s.separated_percent(), 50.0);
  // The gap between the groups (frames 40-50): 8 of its 10 frames garbage.
  EXPECT_EQ(s.gap_frames, 10);
  EXPECT_DOUBLE_EQ(s.gap_garbage_percent(), 80.0);
  EXPECT_EQ(s.frames_correct, 10 + 20 + 6 + 2 + 0 + 0 + 10);
  SegmentationScore t = s;
  t.add(s);
  EXPECT_EQ(t.frames, 180);
  EXPECT_DOUBLE_EQ(t.separated_percent(), 50.0);
  EXPECT_DOUBLE_EQ(SegmentationScore{}.frame_accuracy(), 0.0);  // empty: no division by zero
}

TEST(GReportMetrics, ErrorMarksOfAHandMadeSegmentation) {
  auto ref = segs({{0, 10, "SIL"}, {10, 30, "Tip"}, {30, 40, "REL"}, {40, 50, "SIL"}});
  auto rec = segs({{0, 12, "SIL"}, {12, 30, "Lat"}, {30, 36, "REL"}, {36, 38, "GARB"}, {38, 50, "SIL"}});
  auto m = error_marks(ref, rec);
  ASSERT_EQ(m.size(), 4u);
  // The first silence runs 2 frames into the grasp; Lat stands for Tip; the
  // garbage lies inside a release that is recognised; the last silence
  // begins 2 frames early.
  EXPECT_EQ(m[0].start, 10); EXPECT_EQ(m[0].end, 12); EXPECT_EQ(m[0].kind, ErrorKind::Bound);
  EXPECT_EQ(m[1].start, 12); EXPECT_EQ(m[1].end, 30); EXPECT_EQ(m[1].kind, ErrorKind::WrongLabel);
  EXPECT_EQ(m[2].start, 36); EXPECT_EQ(m[2].end, 38); EXPECT_EQ(m[2].kind, ErrorKind::Insertion);
  EXPECT_EQ(m[3].start, 38); EXPECT_EQ(m[3].end, 40); EXPECT_EQ(m[3].kind, ErrorKind::Bound);
  EXPECT_TRUE(error_marks(ref, ref).empty());
}

TEST(GReportMetrics, LabelTimesToFrames) {
  LabelList l;
  l.labels = {{0, 2600000, "SIL", {}, {}, {}}, {2600000, 9400000, "GARB", {}, {}, {}}};
  auto s = to_segments(l);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].start, 26);
  EXPECT_EQ(s[1].end, 94);
  EXPECT_EQ(kind_of("REL"), LabelKind::Release);
  EXPECT_EQ(kind_of("TVII"), LabelKind::Grasp);
}

TEST(GReportParse, WordResultsOfGoldenHResults) {
  WordResults w = parse_word_results(test::slurp(test::golden("htk/results.txt")), "results.txt");
  EXPECT_DOUBLE_EQ(w.correct, 82.61);
  EXPECT_DOUBLE_EQ(w.accuracy, 69.57);
  EXPECT_EQ(w.hits, 38);
  EXPECT_EQ(w.insertions, 6);
  EXPECT_EQ(w.total, 46);
  HtkError e = test::expect_htk_error([] { parse_word_results("SENT: %Correct=1", "x.txt"); });
  EXPECT_EQ(e.code(), 5010);
  EXPECT_NE(std::string(e.what()).find("x.txt"), std::string::npos);
}

TEST(GReportParse, ConfusionMatricesOfGoldenHResults) {
  Confusion c = parse_confusion(test::slurp(test::golden("htk/results_conf.txt")), "conf");
  EXPECT_EQ(c.columns, (std::vector<std::string>{"TVI", "PMF", "Tip", "PE", "Add", "REL", "GARB", "SIL"}));
  ASSERT_EQ(c.rows.size(), 15u);
  EXPECT_EQ(c.rows[0], "PoS");
  EXPECT_EQ(c.counts[0], (std::vector<int>{0, 0, 1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(c.rows[13], "GARB");
  EXPECT_EQ(c.counts[13][6], 3);
  EXPECT_EQ(c.deletions[13], 1);
  EXPECT_EQ(c.insertions, (std::vector<int>{1, 1, 1, 0, 2, 0, 1, 0}));

  Confusion p = parse_confusion(test::slurp(test::golden("formats/hresults/p.txt")), "p");
  EXPECT_EQ(p.columns.size(), 10u);
  EXPECT_EQ(p.columns[1], "GARB");
  EXPECT_EQ(p.rows.back(), "Add");
  EXPECT_EQ(p.deletions.back(), 1);

  EXPECT_EQ(test::expect_htk_error([] { parse_confusion("WORD: x\n", "a"); }).code(), 5010);
  std::string broken = test::slurp(test::golden("htk/results_conf.txt"));
  broken.replace(broken.find(" PoS   0   0   1"), 16, " PoS   0   x   1");
  EXPECT_EQ(test::expect_htk_error([&] { parse_confusion(broken, "b"); }).code(), 5010);
}

TEST(GReportFigures, SvgAreWellFormedAndCarryTheNames) {
  std::vector<SegmentationBar> bars = {
      {"reference", segs({{0, 50, "SIL"}, {50, 150, "PoS"}, {150, 190, "REL"}, {190, 240, "GARB"}})},
      {"16: angles & <only>", segs({{0, 60, "SIL"}, {60, 150, "Lat"}, {150, 240, "REL"}})}};
  // Traces: 16 angles, 16 tactile sensors and their maximum, one polyline each.
  DemoTraces traces;
  for (int f = 0; f < 240; ++f) {
    traces.angles.push_back(std::vector<float>(16, 0.5f));
    traces.tactile.push_back(std::vector<float>(16, f >= 50 && f < 150 ? 20.0f : 0.0f));
    traces.maximum.push_back(traces.tactile.back()[0]);
  }
  std::string svg = segmentation_svg("Fig. 7", bars, &traces), why;
  EXPECT_TRUE(well_formed(svg, &why)) << why;
  EXPECT_NE(svg.find(">PoS</text>"), std::string::npos);
  EXPECT_NE(svg.find(">Lat</text>"), std::string::npos);
  EXPECT_NE(svg.find("16: angles &amp; &lt;only&gt;"), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#d62020\""), std::string::npos);  // grasp red
  EXPECT_NE(svg.find("fill=\"#000000\""), std::string::npos);  // silence black
  size_t lines = 0;
  for (size_t at = 0; (at = svg.find("<polyline", at)) != std::string::npos; ++at) ++lines;
  EXPECT_EQ(lines, 33u);
  EXPECT_NE(svg.find("fill=\"#e0119d\""), std::string::npos);  // Lat for PoS: a wrong label
  EXPECT_TRUE(well_formed(segmentation_svg("no traces", bars, nullptr), &why)) << why;

  Confusion c = parse_confusion(test::slurp(test::golden("htk/results_conf.txt")), "conf");
  std::string heat = confusion_svg("Confusion", c);
  EXPECT_TRUE(well_formed(heat, &why)) << why;
  // One cell per count, plus the Del column and the Ins row, and the two
  // five-step scales of the legend.
  size_t cells = 0;
  for (size_t at = 0; (at = heat.find("<rect x=", at)) != std::string::npos; ++at) ++cells;
  EXPECT_EQ(cells, 15u * 9 + 8 + 2 * 5);
  // Errors on their own scale: the matrix's largest off-diagonal, Del or
  // Ins count is drawn in full red.
  EXPECT_NE(heat.find("fill=\"rgb(255,0,0)\""), std::string::npos);
  EXPECT_NE(heat.find("errors (count)"), std::string::npos);
}

TEST(GReportFigures, TablesCarryOursAndThePapers) {
  Report r;
  r.single_user = {{"u1", {}, {}}, {"u2", {}, {}}};
  r.single_user[0].ours.accuracy = 84.25;
  attach_paper_figures(r.single_user, paper_single_user(), std::nullopt);
  r.multi_user = {{"u1", {}, {}}, {"total", {}, {}}};
  attach_paper_figures(r.multi_user, paper_multi_user(), kPaperMultiUserTotal);
  EXPECT_DOUBLE_EQ(*r.single_user[1].paper, 88.7);
  EXPECT_DOUBLE_EQ(*r.multi_user[1].paper, 90.9);
  std::string text = tables_text(r);
  EXPECT_NE(text.find("84.25%   92.2%  -7.95"), std::string::npos) << text;
  std::string html = report_html(r), why;
  EXPECT_TRUE(well_formed(html, &why)) << why;
  EXPECT_NE(html.find("<td>92.2 %</td><td>-7.95</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>90.9 %</td>"), std::string::npos);
}

TEST(GReportTool, WritesReportFromGoldenRun) {
  test::TempDir dir;
  std::string g = test::golden("htk/");
  auto r = test::run(test::tool("GReport") + " -o rep -s '33 dims' " + g + "rec.mlf " + g +
                         "results.txt -m u1 " + g + "results.txt -M " + g + "results.txt -c " + g +
                         "results_conf.txt -f u1_test_001 -i seed=7 -n 'best of 5' " + g +
                         "results.txt " + test::golden("corpus/ref.mlf"),
                     dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Table 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("69.57%"), std::string::npos) << r.out;
  for (const char* f : {"rep/report.html", "rep/confusion.svg", "rep/fig7_u1_test_001.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::string html = test::slurp(dir / "rep/report.html"), why;
  EXPECT_TRUE(well_formed(html, &why)) << why;
  EXPECT_NE(html.find("Test demonstration u1_test_001"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>seed</td><td>7</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("best of 5: word accuracy 69.57 %"), std::string::npos);

  // A demonstration that no system recognised: error, and no report written.
  r = test::run(test::tool("GReport") + " -o bad -s x " + g + "rec.mlf " + g +
                    "results.txt -f u9_test_001 " + test::golden("corpus/ref.mlf"),
                dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("u9_test_001"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad/report.html"));
  r = test::run(test::tool("GReport") + " -s x nosuch.mlf r.txt " + test::golden("corpus/ref.mlf"),
                dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nosuch.mlf"), std::string::npos) << r.err;
}
