// HInit against HTK 3.4.1: the golden recipe's hmm1 models and logs, a
// small corpus of our own (other dimension, skip transitions with two
// mixtures, ergodic, tied variance, -v -i -e -u), and the error paths.
#include <gtest/gtest.h>

#include <filesystem>

#include "hmmdefs/train/vector_cluster.h"
#include "tests/tools/segment_trainer_support.h"

using namespace ghtk;
using namespace ghtk::test;

TEST(HInitCluster, SplitsTwoGroups) {
  std::vector<float> pts = {0.0f, 0.1f, 0.2f, 0.1f, 10.0f, 10.2f, 10.1f};
  std::vector<const float*> items;
  for (const float& p : pts) items.push_back(&p);
  const std::vector<Cluster> cl = flat_cluster(items, 1, 2);
  ASSERT_EQ(cl.size(), 2u);
  const Cluster& lo = cl[0].mean[0] < cl[1].mean[0] ? cl[0] : cl[1];
  const Cluster& hi = cl[0].mean[0] < cl[1].mean[0] ? cl[1] : cl[0];
  EXPECT_EQ(lo.size, 4);
  EXPECT_EQ(hi.size, 3);
  EXPECT_FLOAT_EQ(lo.mean[0], 0.1f);
  EXPECT_NEAR(lo.var[0], 0.005, 1e-7);
  EXPECT_NEAR(hi.mean[0], 10.1, 1e-5);
}

TEST(HInitCluster, TooFewItems) {
  const float p = 1.0f;
  const HtkError e = expect_htk_error([&] { flat_cluster({&p}, 1, 2); });
  EXPECT_EQ(e.code(), 7120);
}

TEST(HInitGolden, RecipeHmm1AndLogs) {
  TempDir d;
  make_golden_workdir(d.path());
  for (auto [label, proto] : {std::pair<std::string, std::string>{"PoS", "lr9"},
                              {"GARB", "garb5"},
                              {"SIL", "sil3"}}) {
    const std::string cmd = "HInit -T 1 -C config -H hmm0/macros -I corpus/ref.mlf -l " + label +
                            " -m 1 -o " + label + " -M hmm1 -S train.scp proto/" + proto;
    std::filesystem::create_directories(d / "hmm1");
    const RunResult r = run_line(cmd, d.path());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, golden_log("HInit_" + label + ".log")) << label;
    expect_same_hmm_text(slurp(d / ("hmm1/" + label)), slurp(golden("htk/hmm1/" + label)), label,
                         1e-6);
  }
  expect_same_hmm_text(slurp(d / "hmm1/macros"), slurp(golden("htk/hmm1/macros")), "macros");
}

TEST(HInitInitCorpus, MatchesHtkOnSkipErgodicAndTiedModels) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  const std::vector<std::string> cmds = command_lines(init_data("commands.txt"));
  for (int i = 3; i < 7; ++i) {
    ASSERT_TRUE(cmds[i].rfind("HInit", 0) == 0);
    for (const char* dir : {"hmm1", "hmm1t", "hmm1n"}) std::filesystem::create_directories(d / dir);
    const RunResult r = run_line(cmds[i], d.path());
    ASSERT_EQ(r.status, 0) << cmds[i] << "\n" << r.err;
    EXPECT_EQ(r.out, slurp(init_data("htk/logs/cmd" + std::to_string(i + 1) + ".log"))) << cmds[i];
  }
  expect_same_files(d.path(), init_data("htk"),
                    {"hmm1/S", "hmm1/B", "hmm1/macros", "hmm1t/T", "hmm1t/tmacros", "hmm1n/erg3"});
}

namespace {

RunResult run_failing(const std::string& cmd, TempDir& d) {
  copy_tree(init_data("input"), d.path());
  std::filesystem::create_directory(d / "err");
  return run_line(cmd, d.path());
}

}  // namespace

TEST(HInitErrors, HtkErrorsAndNoOutput) {
  const std::vector<std::string> cmds = command_lines(init_data("errors.txt"));
  for (int i = 0; i < 2; ++i) {
    TempDir d;
    const RunResult r = run_failing(cmds[i], d);
    EXPECT_NE(r.status, 0);
    // HTK prints its trace on stdout and the error on stderr; the logs hold both.
    EXPECT_EQ(r.out + r.err, slurp(init_data("htk/logs/err" + std::to_string(i + 1) + ".log")));
    EXPECT_TRUE(std::filesystem::is_empty(d / "err")) << cmds[i];
  }
}

TEST(HInitErrors, KindMismatch) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  std::string p = slurp(d / "proto/erg3");
  p.replace(p.find("<USER>"), 6, "<MFCC>");
  p.replace(p.find("\"erg3\""), 6, "\"mf3\"");
  spit(d / "proto/mf3", p);
  std::filesystem::create_directory(d / "err");
  const RunResult r =
      run_line("HInit -C config -I ref.mlf -l B -M err -S train.scp proto/mf3", d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2150]  CheckData: Parameterisation in data/f01.usr[USER] is "
                       "incompatible with hmm proto/mf3[MFCC]"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(d / "err"));
}

TEST(HInitErrors, LabelsDataAndOptions) {
  expect_tool_failure("HInit -C config -L nolabs -l B -M err -S train.scp proto/erg3",
                      "ERROR [+6510]  LOpen: Unable to open label file nolabs/f01.lab");
  expect_tool_failure("HInit -C config -I ref.mlf -l ZZZ -M err -S train.scp proto/erg3",
                      "ERROR [+2121]  HInit: Too Few Observation Sequences [0]");
  expect_tool_failure("HInit -C config -I ref.mlf -l B -M err proto/erg3 data/f01.usr data/none.usr",
                      "ERROR [+2150]  LoadFile: Config parameters invalid");
  expect_tool_failure("HInit -C config -u mq -M err proto/erg3 data/f01.usr",
                      "ERROR [+2120]  SetuFlags: Unknown update flag q");
  expect_tool_failure("HInit -C config -M err proto/erg3",
                      "ERROR [+2119]  HInit: training data file name expected");
}
