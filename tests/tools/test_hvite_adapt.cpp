// HVite -k against HTK 3.4.1 (tests/golden/adapt): decoding each speaker's
// test files with HTK's own MLLRMEAN and CMLLR transforms gives HTK's
// recognition output byte for byte; without -k, the speaker-independent
// output; a file the speaker mask does not match fails as in HTK.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string gold(const std::string& f) { return source("tests/golden/adapt/" + f); }

RunResult hvite(const TempDir& d, const std::string& adapt, const std::string& mlf) {
  std::filesystem::copy(gold("in"), d.path(), std::filesystem::copy_options::recursive);
  std::filesystem::copy(gold("out"), d / "htk", std::filesystem::copy_options::recursive);
  return run(tool("HVite") + " " + adapt +
                 "-C config -H hmm7b/macros -H hmm7b/hmmdefs -S test.scp -l '*' -i " + mlf +
                 " -w wdnet -p 0.0 -s 5.0 dict monophones1",
             d.path());
}

TEST(HViteAdapt, SpeakerIndependentAsHtk) {
  TempDir d;
  const RunResult r = hvite(d, "", "si.mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "si.mlf"), slurp(gold("out/recout_si.mlf")));
}

// HVite -k with HTK's transforms of kind `k` (mllr, cmllr).
void expect_adapted_as_htk(const std::string& k) {
  TempDir d;
  const RunResult r =
      hvite(d, "-k -J htk/" + k + " " + k + " -J classes -h '*/%%%%_*.mfc' ", k + ".mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / (k + ".mlf")), slurp(gold("out/recout_" + k + ".mlf"))) << k;
}

TEST(HViteAdapt, MllrMeanTransformsAsHtk) { expect_adapted_as_htk("mllr"); }
TEST(HViteAdapt, CmllrTransformsAsHtk) { expect_adapted_as_htk("cmllr"); }

// The -T 1 lines (best paths, scores, active tokens) as HTK's.
TEST(HViteAdapt, TraceAsHtk) {
  TempDir d;
  const RunResult r = hvite(d, "-T 1 -k -J htk/cmllr cmllr -J classes -h '*/%%%%_*.mfc' ", "x.mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(gold("out/hvite_cmllr_t1.log")));
}

TEST(HViteAdaptErrors, MaskNotMatchingIs999) {
  TempDir d;
  const RunResult r =
      hvite(d, "-k -J htk/mllr mllr -J classes -h '*/%%%%%%%%%%%%%%%%.mfc' ", "x.mlf");
  EXPECT_EQ(r.status, 999 % 256);
  EXPECT_NE(
      r.err.find("Input xform mask */%%%%%%%%%%%%%%%%.mfc does not match filename mfc/spkf_61.mfc"),
      std::string::npos)
      << r.err;
}

// HTK 3.4.1: "HVite: cannot have -J as the last option", exit 15.
TEST(HViteAdaptErrors, TransformDirectoryAsTheLastOption) {
  TempDir d;
  std::filesystem::copy(gold("in"), d.path(), std::filesystem::copy_options::recursive);
  const RunResult r = run(tool("HVite") + " -k -C config -H hmm7b/macros -H hmm7b/hmmdefs -S test.scp "
                          "-i x.mlf -w wdnet -J classes dict monophones1", d.path());
  EXPECT_EQ(r.status, 2319 % 256);
  EXPECT_NE(r.err.find("ERROR [+2319]  HVite: cannot have -J as the last option"), std::string::npos)
      << r.err;
}

TEST(HViteAdaptErrors, MissingTransformIs7035) {
  TempDir d;
  const RunResult r = hvite(d, "-k -J classes -h '*/%%%%_*.mfc' ", "x.mlf");
  EXPECT_EQ(r.status, 7035 % 256);
  EXPECT_NE(r.err.find("Failed to find macroname spkf"), std::string::npos) << r.err;
}

}  // namespace
