// GReport: the grasp experiment's tables (beside the paper's figures), the
// segmentation study, Fig. 7/8-style pictures of test demonstrations, the
// confusion heat map, N-best and lattice results and one HTML report, from
// the reference MLF, the recognisers' MLFs, HResults' outputs, the
// demonstrations' feature files and the lattices.
#include <filesystem>
#include <fstream>

#include "grasp/mlf_scoring.h"
#include "grasp/report.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"

using namespace ghtk;
using namespace ghtk::grasp;

namespace {
WordResults words_of(const std::string& path) { return parse_word_results(read_file(path), path); }
std::vector<AccuracyRow> rows_of(const Args& a, char letter) {
  std::vector<AccuracyRow> rows;
  for (const OptionValue* o : a.all(letter)) rows.push_back({o->values[0], words_of(o->values[1]), {}});
  return rows;
}
// A demonstration's 33 features (16 angles, 16 tactile, their maximum).
DemoTraces traces_of(const std::string& file) {
  Observations obs = read_observations(file, Config{});
  if (obs.dim() < 33) raise(5010, "GReport: " + file + " has fewer than the 33 features to draw");
  DemoTraces t;
  for (int f = 0; f < obs.frames(); ++f) {
    t.angles.emplace_back(obs.data.row(f).data(), obs.data.row(f).data() + 16);
    t.tactile.emplace_back(obs.data.row(f).data() + 16, obs.data.row(f).data() + 32);
    t.maximum.push_back(obs.data(f, 32));
  }
  return t;
}

// The lattices (*.lat) of a directory: their count and the N= and L= of
// their headers.
LatticeSummary lattices_in(const std::string& dir) {
  LatticeSummary s;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".lat") continue;
    ++s.lattices;
    std::ifstream in(e.path());
    for (std::string word; in >> word;)
      if (word.rfind("N=", 0) == 0) s.nodes += std::atoll(word.c_str() + 2);
      else if (word.rfind("L=", 0) == 0) {
        s.arcs += std::atoll(word.c_str() + 2);
        break;
      }
  }
  if (ec) raise(5010, "GReport: Cannot read directory " + dir);
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "GReport";
  spec.synopsis = "GReport [options] refMLF";
  spec.options = {
      {'c', "s", "f", "HResults -p output: confusion heat map", "none"},
      {'f', "s", "n", "Draw test demonstration n (Figs. 7, 8), repeatable", "none"},
      {'F', "s", "dir", "Feature files dir/n.usr (33 features) of the demonstrations drawn", "none"},
      {'i', "s", "k=v", "Run information k: v, repeatable", "none"},
      {'l', "s", "dir", "Word lattices (*.lat) of the multi-user system", "none"},
      {'n', "ss", "n f", "N-best result n: HResults -d output f", "none"},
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
    for (const OptionValue* o : a.all('i')) {
      const std::string& kv = o->values[0];
      size_t eq = kv.find('=');
      if (eq == std::string::npos) raise(5020, "GReport: -i " + kv + ": key=value expected");
      rep.run.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    }
    for (const OptionValue* o : a.all('n')) rep.nbest = AccuracyRow{o->values[0], words_of(o->values[1]), {}};
    if (a.has('l')) rep.lattices = lattices_in(a.str('l'));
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
      std::optional<DemoTraces> traces;
      if (a.has('F')) traces = traces_of(join_path(a.str('F'), name + ".usr"));
      std::string svg = segmentation_svg("Segmentation of " + name, bars, traces ? &*traces : nullptr);
      rep.demonstrations.push_back({"Test demonstration " + name, svg});
      files.push_back({"fig7_" + name + ".svg", svg});
    }
    if (a.has('c')) {
      Confusion c = parse_confusion(read_file(a.str('c')), a.str('c'));
      std::string svg = confusion_svg(
          "Confusion matrix of the multi-user system (rows: reference, columns: recognised)", c);
      rep.figures.push_back({"Confusion matrix from " + a.str('c'), svg});
      files.push_back({"confusion.svg", svg});
    }
    files.push_back({"report.html", report_html(rep)});
    for (const auto& [name, text] : files) write_file_atomic(join_path(dir, name), text);
    r.print(tables_text(rep));
    return 0;
  });
}
