// HRest against HTK 3.4.1: the golden recipe's hmm2 models and logs, a
// small corpus of our own (two-mixture skip model, ergodic, tied variance
// macro, -v -i -e -u -w), and the error paths.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/tools/segment_trainer_support.h"

using namespace ghtk;
using namespace ghtk::test;

TEST(HRestGolden, RecipeHmm2AndLogs) {
  TempDir d;
  make_golden_workdir(d.path());
  copy_tree(golden("htk/hmm1"), d / "hmm1");
  std::filesystem::create_directories(d / "hmm2");
  for (const std::string label : {"PoS", "GARB", "SIL"}) {
    const std::string cmd = "HRest -T 1 -C config -H hmm0/macros -I corpus/ref.mlf -l " + label +
                            " -m 1 -M hmm2 -S train.scp hmm1/" + label;
    const RunResult r = run_line(cmd, d.path());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, golden_log("HRest_" + label + ".log")) << label;
    expect_same_hmm_text(slurp(d / ("hmm2/" + label)), slurp(golden("htk/hmm2/" + label)), label,
                         1e-6);
  }
  expect_same_hmm_text(slurp(d / "hmm2/macros"), slurp(golden("htk/hmm2/macros")), "macros");
}

TEST(HRestInitCorpus, MatchesHtkOnMixturesErgodicAndTiedModels) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  // HRest starts from HTK's HInit outputs.
  for (const char* dir : {"hmm1", "hmm1t", "hmm1n"}) copy_tree(init_data(std::string("htk/") + dir), d / dir);
  for (const char* dir : {"hmm2", "hmm2t", "hmm2n"}) std::filesystem::create_directories(d / dir);
  const std::vector<std::string> cmds = command_lines(init_data("commands.txt"));
  for (int i = 7; i < 11; ++i) {
    ASSERT_TRUE(cmds[i].rfind("HRest", 0) == 0);
    const RunResult r = run_line(cmds[i], d.path());
    ASSERT_EQ(r.status, 0) << cmds[i] << "\n" << r.err;
    EXPECT_EQ(r.out, slurp(init_data("htk/logs/cmd" + std::to_string(i + 1) + ".log"))) << cmds[i];
  }
  expect_same_files(d.path(), init_data("htk"),
                    {"hmm2/S", "hmm2/B", "hmm2/macros", "hmm2t/T", "hmm2t/tmacros", "hmm2n/erg3"});
}

namespace {

RunResult run_failing(const std::string& cmd, TempDir& d) {
  copy_tree(init_data("input"), d.path());
  copy_tree(init_data("htk/hmm1"), d / "hmm1");
  std::filesystem::create_directory(d / "err");
  return run_line(cmd, d.path());
}

}  // namespace

TEST(HRestErrors, TooFewExamples) {
  const std::string cmd = command_lines(init_data("errors.txt"))[2];
  TempDir d;
  const RunResult r = run_failing(cmd, d);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(r.out + r.err, slurp(init_data("htk/logs/err3.log")));
  EXPECT_TRUE(std::filesystem::is_empty(d / "err"));
}

TEST(HRestErrors, DimensionMismatch) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  std::filesystem::create_directory(d / "err");
  // The 3-dimensional model on 6-dimensional data (deltas appended).
  spit(d / "config6", "TARGETKIND = USER_D\n");
  const RunResult r = run_line("HRest -C config6 -M err proto/erg3 data/f01.usr", d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2250]  CheckData: Parameterisation in data/f01.usr[USER_D] is "
                       "incompatible with hmm proto/erg3[USER]"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(d / "err"));
}

TEST(HRestErrors, SegmentsModelAndOptions) {
  expect_tool_failure("HRest -C config -I ref.mlf -l ZZZ -M err -S train.scp hmm1/B",
                      "ERROR [+2221]  HRest: Too Few Training Examples [0]");
  expect_tool_failure("HRest -C config -M err hmm1/none data/f01.usr",
                      "FATAL ERROR - Terminating program HRest");
  expect_tool_failure("HRest -C config -u tz -M err hmm1/B data/f01.usr",
                      "ERROR [+2220]  SetuFlags: Unknown update flag z");
  expect_tool_failure("HRest -C config -i 0 -M err hmm1/B data/f01.usr", "ERROR [+");
}

namespace {

// Runs lines first..first+2 of commands.txt (HCompV, HInit, HRest writing
// into <prefix>0..2) and compares logs and models with HTK's.
void expect_chain_matches_htk(int first, const std::string& prefix,
                              const std::vector<std::string>& files) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  const std::vector<std::string> cmds = command_lines(init_data("commands.txt"));
  for (int i = first; i < first + 3; ++i) {
    std::filesystem::create_directories(d / (prefix + std::to_string(i - first)));
    const RunResult r = run_line(cmds[i], d.path());
    ASSERT_EQ(r.status, 0) << cmds[i] << "\n" << r.err;
    EXPECT_EQ(r.out, slurp(init_data("htk/logs/cmd" + std::to_string(i + 1) + ".log"))) << cmds[i];
  }
  expect_same_files(d.path(), init_data("htk"), files);
}

}  // namespace

TEST(HRestInitCorpus, TwoStreamChainHCompVHInitHRest) {
  expect_chain_matches_htk(12, "ms", {"ms0/ms3", "ms0/vFloors", "ms1/ms3", "ms2/ms3"});
}

TEST(HRestInitCorpus, FullCovarianceChainHCompVHInitHRest) {
  expect_chain_matches_htk(15, "fc", {"fc0/fc3", "fc0/vFloors", "fc1/fc3", "fc2/fc3"});
}
