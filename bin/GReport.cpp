// GReport: the grasp experiment's tables (beside the paper's figures), the
// segmentation study, Fig. 7-style segmentation pictures, the confusion
// heat map and one HTML report, from the reference MLF, the recognisers'
// MLFs and HResults' outputs.
#include <filesystem>

#include "grasp/mlf_scoring.h"
#include "grasp/report.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

using namespace ghtk;
using namespace ghtk::grasp;

namespace {
WordResults words_of(const std::string& path) { return parse_word_results(read_file(path), path); }
std::vector<AccuracyRow> rows_of(const Args& a, char letter) {
  std::vector<AccuracyRow> rows;
  for (const OptionValue* o : a.all(letter)) rows.push_back({o->values[0], words_of(o->values[1]), {}});
  return rows;
}
}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "GReport";
  spec.synopsis = "GReport [options] refMLF";
  spec.options = {
      {'c', "s", "f", "HResults -p output: confusion heat map", "none"},
      {'f', "s", "n", "Draw test demonstration n (Fig. 7), repeatable", "none"},
      {'m', "ss", "u f", "Table 3 row: multi-user system on user u, HResults output f", "none"},
      {'M', "s", "f", "Table 3 total: HResults output f", "none"},
      {'o', "s", "dir", "Output directory of report.html and the SVG figures", "."},
      {'s', "sss", "n m f", "Segmentation study row n: recognised MLF m, HResults output f", "none"},
      {'u', "ss", "u f", "Table 2 row: single-user system of user u, HResults output f", "none"}};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    if (a.positional().size() != 1) raise(5020, "GReport: one reference MLF expected");
    LabelStore ref;
    ref.add_mlf(a.positional()[0]);
    Report rep;
    rep.single_user = rows_of(a, 'u');
    attach_paper_figures(rep.single_user, paper_single_user(), std::nullopt);
    rep.multi_user = rows_of(a, 'm');
    if (a.has('M')) rep.multi_user.push_back({"total", words_of(a.str('M')), {}});
    attach_paper_figures(rep.multi_user, paper_multi_user(), kPaperMultiUserTotal);
    std::vector<ScoredMlf> scored;
    for (const OptionValue* o : a.all('s')) {
      scored.push_back(score_mlf(ref, o->values[1]));
      rep.segmentation.push_back({o->values[0], words_of(o->values[2]), scored.back().total});
    }
    std::string dir = a.str_or('o', ".");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) raise(5010, "GReport: Cannot create directory " + dir);
    std::vector<std::pair<std::string, std::string>> files;
    for (const OptionValue* o : a.all('f')) {
      const std::string& name = o->values[0];
      std::vector<SegmentationBar> bars = {{"reference", reference_segments(ref, name)}};
      for (size_t i = 0; i < scored.size(); ++i) {
        auto it = scored[i].entries.find(name);
        if (it == scored[i].entries.end())
          raise(5010, "GReport: " + name + " not recognised by system " + rep.segmentation[i].name);
        bars.push_back({rep.segmentation[i].name, it->second});
      }
      std::string svg = segmentation_svg("Segmentation of " + name, bars);
      rep.figures.push_back({"Segmentation of test demonstration " + name +
                                 " (black silence, red grasp, green release, blue garbage)", svg});
      files.push_back({"fig7_" + name + ".svg", svg});
    }
    if (a.has('c')) {
      Confusion c = parse_confusion(read_file(a.str('c')), a.str('c'));
      std::string svg = confusion_svg("Confusion matrix (rows: reference, columns: recognised)", c);
      rep.figures.push_back({"Confusion matrix from " + a.str('c'), svg});
      files.push_back({"confusion.svg", svg});
    }
    files.push_back({"report.html", report_html(rep)});
    for (const auto& [name, text] : files) write_file_atomic(join_path(dir, name), text);
    r.print(tables_text(rep));
    return 0;
  });
}
