// HERest -u a against HTK 3.4.1 (tests/golden/adapt, see its README): the
// same runs on the same data and models give HTK's trace lines and
// transforms that agree with HTK's to within the precision the data allow
// (HTK sums its statistics in single precision), written in HTK's layout;
// the error paths exit with HTK's codes and messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hmmdefs/adapt/adapt_library.h"
#include "hmmdefs/mmf/mmf.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

std::string gold(const std::string& f) { return source("tests/golden/adapt/" + f); }

struct Run {
  TempDir dir;
  RunResult result;
};

// Our HERest in a fresh copy of the inputs, with an output directory out/.
std::unique_ptr<Run> herest(const std::string& args) {
  auto r = std::make_unique<Run>();
  std::filesystem::copy(gold("in"), r->dir.path(), std::filesystem::copy_options::recursive);
  std::filesystem::copy(gold("out"), r->dir / "htk", std::filesystem::copy_options::recursive);
  run("mkdir -p out", r->dir.path());
  r->result = run(tool("HERest") + " " + args, r->dir.path());
  return r;
}

const std::string kModels = "-H hmm7b/macros -H hmm7b/hmmdefs ";
const std::string kMask = " -h '*/%%%%_*.mfc' ";
std::string adapt_args(const std::string& cfg, const std::string& ext) {
  return "-T 1 -C config -C " + cfg + " -S adapt.scp -I adaptPhones.mlf " + kModels +
         "-u a -K out " + ext + " -J classes" + kMask + "monophones1";
}

// Lines of HTK's log we print the same (all but HModel's own traces).
std::string log_lines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string l; std::getline(in, l);)
    if (l.find("Using baseclass") == std::string::npos && l.find("Attached") == std::string::npos)
      out += l + "\n";
  return out;
}

// Largest difference between two transforms' numbers relative to the
// largest magnitude of the row (or bias) they are in.
double max_rel_diff(const AdaptXForm& a, const AdaptXForm& b) {
  double worst = 0;
  auto rows = [&](const std::vector<float>& x, const std::vector<float>& y, int n) {
    for (size_t r = 0; r < x.size() / n; ++r) {
      double scale = 0;
      for (int c = 0; c < n; ++c) scale = std::max(scale, std::fabs(double(y[r * n + c])));
      for (int c = 0; c < n; ++c)
        worst = std::max(worst, std::fabs(double(x[r * n + c]) - y[r * n + c]) / scale);
    }
  };
  EXPECT_EQ(a.xforms.size(), b.xforms.size());
  for (size_t i = 0; i < a.xforms.size() && i < b.xforms.size(); ++i) {
    rows(a.xforms[i].bias, b.xforms[i].bias, static_cast<int>(b.xforms[i].bias.size()));
    for (size_t k = 0; k < a.xforms[i].blocks.size(); ++k)
      rows(a.xforms[i].blocks[k].m, b.xforms[i].blocks[k].m, b.xforms[i].blocks[k].cols);
    if (b.xforms[i].log_det != 0)
      worst = std::max(worst, std::fabs(double(a.xforms[i].log_det) - b.xforms[i].log_det) /
                                  std::fabs(double(b.xforms[i].log_det)));
  }
  return worst;
}

AdaptXFormPtr read_xform(HmmSet& hs, const std::string& file, const std::string& name) {
  AdaptLibrary lib(hs, [&](const std::string& n) -> std::optional<MacroFile> {
    const std::string f = n == name ? file : gold("in/classes/" + n);
    if (!std::ifstream(f)) return std::nullopt;
    return MacroFile{f, slurp(f)};
  });
  return lib.xform(name);
}

// Our transform of each speaker against HTK's: same layout and classes,
// numbers within tol.
void expect_xforms(const Run& r, const std::string& htk_dir, const std::string& ext,
                   const std::vector<std::string>& speakers, double tol) {
  HmmSet hs = load_hmm_set({gold("in/hmm7b/macros"), gold("in/hmm7b/hmmdefs")},
                           gold("in/monophones1"), MmfConfig{});
  for (const std::string& s : speakers) {
    const std::string name = s + "." + ext;
    const AdaptXFormPtr ours = read_xform(hs, r.dir / ("out/" + name), name);
    const AdaptXFormPtr theirs = read_xform(hs, gold("out/" + htk_dir + "/" + name), name);
    EXPECT_EQ(ours->assign, theirs->assign) << name;
    EXPECT_EQ(ours->xkind, theirs->xkind) << name;
    const double d = max_rel_diff(*ours, *theirs);
    EXPECT_LT(d, tol) << name;
    std::printf("%s/%s: largest relative difference %.3g\n", htk_dir.c_str(), name.c_str(), d);
  }
}

TEST(HERestAdapt, GlobalMllrMeanAsHtk) {
  auto r = herest(adapt_args("config.global", "mllr"));
  ASSERT_EQ(r->result.status, 0) << r->result.err;
  EXPECT_EQ(log_lines(r->result.out), log_lines(slurp(gold("out/herest_mllr.log"))));
  expect_xforms(*r, "mllr", "mllr", {"spkf", "spkm"}, 1e-4);
}

TEST(HERestAdapt, GlobalCmllrAsHtk) {
  auto r = herest(adapt_args("config.cmllr", "cmllr"));
  ASSERT_EQ(r->result.status, 0) << r->result.err;
  EXPECT_EQ(log_lines(r->result.out), log_lines(slurp(gold("out/herest_cmllr.log"))));
  expect_xforms(*r, "cmllr", "cmllr", {"spkf", "spkm"}, 1e-6);
}

TEST(HERestAdapt, RegressionTreeAsHtk) {
  auto r = herest(adapt_args("config.tree1000", "tree"));
  ASSERT_EQ(r->result.status, 0) << r->result.err;
  EXPECT_EQ(log_lines(r->result.out), log_lines(slurp(gold("out/herest_tree1000.log"))));
  expect_xforms(*r, "tree1000", "tree", {"spkf"}, 1e-4);
  auto c = herest(adapt_args("config.tree.CMLLR", "tree"));
  ASSERT_EQ(c->result.status, 0) << c->result.err;
  EXPECT_EQ(log_lines(c->result.out), log_lines(slurp(gold("out/herest_tree_CMLLR.log"))));
  expect_xforms(*c, "tree_CMLLR", "tree", {"spkf"}, 1e-6);
}

// A run of `-u a` with the given configurations after config (-K out ext).
std::unique_ptr<Run> adapt_run(const std::string& configs, const std::string& ext,
                               const std::string& extra = "") {
  auto r = herest("-C config " + configs + " -S adapt.scp -I adaptPhones.mlf " + kModels +
                  "-u a -K out " + ext + " -J classes" + kMask + extra + "monophones1");
  EXPECT_EQ(r->result.status, 0) << r->result.err;
  return r;
}

TEST(HERestAdapt, AllTransformsInOneTmfInHtksOrder) {
  auto r = adapt_run("-C config.tmf", "mllr", "-z all.tmf ");
  EXPECT_EQ(r->result.out, slurp(gold("out/herest_tmf.log")));
  const std::string ours = slurp(r->dir / "out/all.tmf"), theirs = slurp(gold("out/tmf/all.tmf"));
  EXPECT_EQ(ours.substr(0, 20), theirs.substr(0, 20));  // spkm first, as HTK's hash table
  EXPECT_EQ(ours.find("~a \"spkf.mllr\""), theirs.find("~a \"spkf.mllr\""));
  EXPECT_EQ(ours.size(), theirs.size());
}

// HMODEL: SAVEBASECLASS puts the base classes first, each Gaussian named
// by the item HTK kept (sp's tied state, not sil's), in HTK's order.
TEST(HERestAdapt, TmfWithTheBaseClassesAsHtk) {
  auto r = adapt_run("-C config.tmf -C config.savebase", "mllr", "-z all.tmf ");
  const std::string ours = slurp(r->dir / "out/all.tmf");
  const std::string theirs = slurp(gold("out/tmf_savebase/all.tmf"));
  EXPECT_EQ(ours.substr(0, ours.find("~a")), theirs.substr(0, theirs.find("~a")));
}

TEST(HERestAdapt, BinaryTransformsWithSaveBinary) {
  auto r = adapt_run("-C config.cmllr -C config.bin", "cmllr");
  const std::string ours = slurp(r->dir / "out/spkf.cmllr");
  const std::string theirs = slurp(gold("out/bin/spkf.cmllr"));
  EXPECT_EQ(ours.size(), theirs.size());
  EXPECT_EQ(ours.substr(0, 50), theirs.substr(0, 50));  // the header, up to the numbers
  expect_xforms(*r, "bin", "cmllr", {"spkf", "spkm"}, 1e-6);
}

// -a: HTK's own transforms as input transforms (MLLRMEAN moving the
// means, CMLLR the aligned frames), a new MLLRMEAN transform on top.
TEST(HERestAdapt, InputTransformsAsHtk) {
  auto r = herest("-T 1 -C config -C config.tree1000 -S adapt.scp -I adaptPhones.mlf " + kModels +
                  "-u a -a -J htk/mllr mllr -K out mllr2 -J classes" + kMask + "monophones1");
  ASSERT_EQ(r->result.status, 0) << r->result.err;
  EXPECT_EQ(r->result.out, slurp(gold("out/herest_in_mllr.log")));
  expect_xforms(*r, "in_mllr", "mllr2", {"spkf"}, 1e-4);
  auto c = herest("-T 1 -C config -C config.global -S adapt.scp -I adaptPhones.mlf " + kModels +
                  "-u a -a -J htk/cmllr cmllr -K out mllr2 -J classes" + kMask + "monophones1");
  ASSERT_EQ(c->result.status, 0) << c->result.err;
  EXPECT_EQ(c->result.out, slurp(gold("out/herest_in_cmllr.log")));
  expect_xforms(*c, "in_cmllr", "mllr2", {"spkf"}, 1e-4);
}

// ---- errors: HTK's exit codes and messages ----

void expect_error(const std::string& args, const std::string& htk_name) {
  auto r = herest(args);
  EXPECT_EQ(std::to_string(r->result.status) + "\n", slurp(gold("out/" + htk_name + ".rc")))
      << r->result.err;
  const std::string want = slurp(gold("out/" + htk_name + ".log"));
  const std::string first = want.substr(0, want.find('\n'));
  EXPECT_NE((r->result.err + r->result.out).find(first.substr(first.find(']') + 1)),
            std::string::npos)
      << "want: " << first << "\ngot: " << r->result.err;
}

TEST(HERestAdaptErrors, FileNotMatchingTheSpeakerMask) {
  expect_error("-C config -C config.global -S adapt.scp -I adaptPhones.mlf " + kModels +
                   "-u a -K out x -J classes -h '*/%%%%%%%%%%%%%%%%%%%%%%.mfc' monophones1",
               "err_nomask");
}

TEST(HERestAdaptErrors, BaseClassNotFound) {
  expect_error("-C config -C config.global -S adapt.scp -I adaptPhones.mlf " + kModels +
                   "-u a -K out x" + kMask + "monophones1",
               "err_nobase");
}

TEST(HERestAdaptErrors, TransformsAndModelParametersTogether) {
  expect_error("-C config -C config.global -S adapt.scp -I adaptPhones.mlf " + kModels +
                   "-u am -K out x -J classes" + kMask + "monophones1",
               "err_mixed");
}

TEST(HERestAdaptErrors, TransformDirectoryAsTheLastOption) {
  expect_error("-C config -C config.global -S adapt.scp -I adaptPhones.mlf " + kModels +
                   "-u a -K out x" + kMask + "-J classes monophones1",
               "err_lastJ");
}

// Beyond what was measured against HTK: refused, not run differently.
TEST(HERestAdaptErrors, ModelSetWithAnInputTransformIsRefused) {
  std::string xf = "~j \"id39\"\n <MMFIDMASK> *\n <MFCC_0_D_A>\n <LINXFORM> <VECSIZE> 39\n <BLOCKINFO> 1 39\n"
                   " <BLOCK> 1\n <XFORM> 39 39\n";
  for (int r = 0; r < 39; ++r)
    for (int c = 0; c < 39; ++c) xf += c == r ? " 1.0" : " 0.0";
  TempDir dir;
  std::filesystem::copy(gold("in"), dir.path(), std::filesystem::copy_options::recursive);
  spit(dir / "id39", xf + "\n");
  spit(dir / "config.xf", "MATTRANFN = id39\n");
  run("mkdir -p out", dir.path());
  const RunResult r = run(tool("HERest") + " -C config.xf " + adapt_args("config.global", "mllr"), dir.path());
  EXPECT_EQ(r.status, 999 % 256) << r.err;
  EXPECT_NE(r.err.find("-u a on a model set with an input transform"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir / "out"));
}

}  // namespace
