// GSim: the glove and tactile simulator. Writes the paper's corpus (4 users,
// 28 training and 28 test demonstrations each by default) as raw CSV
// captures, a reference MLF and training/test script files.
#include "grasp/capture_io.h"
#include "grasp/simulator.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "GSim";
  spec.synopsis = "GSim [options] outdir";
  spec.options = {{'n', "i", "N", "Demonstrations per user and set", "28"},
                  {'s', "i", "N", "Random seed", "1"},
                  {'u', "i", "N", "Number of users", "4"},
                  {'v', "f", "f", "Scale all variation and noise by f", "1.0"}};
  spec.usage_notes =
      "\n Writes outdir/csv/uU_{train,test}_NNN.csv (100 Hz, header line, 16 joint\n"
      " angles in rad then 16 pressures in psi), outdir/ref.mlf, outdir/train.scp\n"
      " and outdir/test.scp.\n";
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    if (a.positional().size() != 1) raise(5020, "GSim: one output directory expected");
    grasp::SimOptions opt;
    if (a.has('n')) opt.demos_per_user = static_cast<int>(a.checked_int('n', 1, 10000));
    if (a.has('u')) opt.users = static_cast<int>(a.checked_int('u', 1, 100));
    if (a.has('v')) opt.variability = a.checked_real('v', 0.0, 100.0);
    opt.seed = static_cast<uint64_t>(a.int_or('s', 1));
    auto corpus = grasp::simulate_corpus(opt);
    grasp::write_corpus(a.positional()[0], corpus);
    if (a.trace() & 1) {
      size_t frames = 0;
      for (const auto& c : corpus) frames += c.frames.size();
      r.printf("GSim: %zu captures, %zu frames written to %s\n", corpus.size(), frames,
               a.positional()[0].c_str());
    }
    return 0;
  });
}
