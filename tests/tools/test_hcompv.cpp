// HCompV against HTK 3.4.1: the golden grasp recipe's hmm0 and a small
// corpus of our own (tests/golden/init), plus its error paths.
#include <gtest/gtest.h>

#include <filesystem>

#include "hmmdefs/train/global_stats.h"
#include "tests/tools/segment_trainer_support.h"

using namespace ghtk;
using namespace ghtk::test;

TEST(HCompVStats, MeanAndVarianceBySinglePrecisionSums) {
  GlobalStats st(2);
  const float a[] = {1.0f, 2.0f}, b[] = {3.0f, 2.0f}, c[] = {5.0f, 2.0f};
  st.add(a);
  st.add(b);
  st.add(c);
  std::vector<float> mean, var;
  st.finish(0.5f, mean, var);
  EXPECT_EQ(st.count(), 3);
  EXPECT_FLOAT_EQ(mean[0], 3.0f);
  EXPECT_FLOAT_EQ(mean[1], 2.0f);
  EXPECT_FLOAT_EQ(var[0], 35.0f / 3.0f - 9.0f);
  EXPECT_FLOAT_EQ(var[1], 0.5f);  // zero variance raised to -v
}

TEST(HCompVStats, FewerThanTwoFramesIsAnError) {
  GlobalStats st(1);
  const float a[] = {1.0f};
  st.add(a);
  std::vector<float> mean, var;
  const HtkError e = expect_htk_error([&] { st.finish(0.0f, mean, var); });
  EXPECT_EQ(e.code(), 2021);
}

TEST(HCompVStats, VarFloorText) {
  EXPECT_EQ(format_var_floors({2.0f, 4.0f, 8.0f}, {2, 1}, 0.5f),
            "~v varFloor1\n<Variance> 2\n 1.000000e+00 2.000000e+00\n"
            "~v varFloor2\n<Variance> 1\n 4.000000e+00\n");
}

TEST(HCompVGolden, RecipeHmm0IsByteIdentical) {
  TempDir d;
  make_golden_workdir(d.path());
  for (const char* proto : {"lr9", "sil3", "garb5"}) {
    const std::string cmd =
        std::string("HCompV -T 1 -C config -f 0.01 -m -S train.scp -M hmm0 proto/") + proto;
    const RunResult r = run_line(cmd, d.path());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, golden_log(std::string("HCompV_") + proto + ".log"));
    EXPECT_EQ(slurp(d / (std::string("hmm0/") + proto)), slurp(golden("htk/hmm0/") + proto)) << proto;
    EXPECT_EQ(slurp(d / "hmm0/vFloors"), slurp(golden("htk/hmm0/vFloors")));
  }
}

TEST(HCompVInitCorpus, MatchesHtkOnOtherDimensionSegmentsAndTiedMacros) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  const std::vector<std::string> cmds = command_lines(init_data("commands.txt"));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(cmds[i].rfind("HCompV", 0) == 0);
    std::filesystem::create_directories(d / (i == 0 ? "hmm0" : "hmm0s"));
    const RunResult r = run_line(cmds[i], d.path());
    ASSERT_EQ(r.status, 0) << cmds[i] << "\n" << r.err;
    EXPECT_EQ(r.out, slurp(init_data("htk/logs/cmd" + std::to_string(i + 1) + ".log"))) << cmds[i];
  }
  expect_same_files(d.path(), init_data("htk"),
                    {"hmm0/erg3", "hmm0/vFloors", "hmm0s/segA", "hmm0s/vFloors", "hmm0s/tied3",
                     "hmm0s/tmacros"});
}

TEST(HCompVErrors, DimensionMismatch) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  // A 4-dimensional prototype for the 3-dimensional data.
  std::string p = slurp(d / "proto/erg3");
  for (auto [from, to] : {std::pair<std::string, std::string>{"<VECSIZE> 3", "<VECSIZE> 4"},
                          {"\"erg3\"", "\"d4\""}})
    p.replace(p.find(from), from.size(), to);
  for (std::string tag : {"<MEAN> 3\n 0.0 0.0 0.0", "<VARIANCE> 3\n 1.0 1.0 1.0"}) {
    std::string four = tag.substr(0, tag.find(' ')) + " 4" + tag.substr(tag.find('\n')) +
                       (tag[1] == 'M' ? " 0.0" : " 1.0");
    for (size_t at; (at = p.find(tag)) != std::string::npos;) p.replace(at, tag.size(), four);
  }
  spit(d / "proto/d4", p);
  std::filesystem::create_directory(d / "out");
  const RunResult r = run_line("HCompV -C config -M out -S train.scp proto/d4", d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2050]  CheckData: Vector size in data/f01.usr[3] is "
                       "incompatible with hmm proto/d4[4]"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(d / "out"));
}

TEST(HCompVErrors, SegmentsDataAndModel) {
  expect_tool_failure("HCompV -C config -f 0.01 -l ZZZ -I ref.mlf -M err -S train.scp proto/erg3",
                      "ERROR [+2021]  CalcCovs: Only 0 speech frames accumulated");
  expect_tool_failure("HCompV -C config -f 0.01 -M err proto/erg3 data/f01.usr data/none.usr",
                      "ERROR [+2050]  LoadFile: Config parameters invalid");
  expect_tool_failure("HCompV -C config -M err proto/none data/f01.usr", "ERROR [+");
  expect_tool_failure("HCompV -C config -M err proto/erg3",
                      "ERROR [+2019]  HCompV: Training data file name expected");
}

TEST(HCompVCmv, PerSpeakerNormalisationMatchesHtk) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  std::filesystem::create_directory(d / "cmv");
  const std::string cmd = command_lines(init_data("commands.txt"))[11];
  const RunResult r = run_line(cmd, d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(init_data("htk/logs/cmd12.log")));
  for (const char* spk : {"1", "2", "3", "4", "5", "6"})
    EXPECT_EQ(slurp(d / (std::string("cmv/") + spk)),
              slurp(init_data(std::string("htk/cmv/") + spk)))
        << spk;
}

TEST(HCompVCmv, Errors) {
  expect_tool_failure("HCompV -C config -c err -k x% -S train.scp",
                      "ERROR [+2039]  HCompV: AccGenUtt: speaker pattern matching failure on "
                      "file: data/f01.usr");
  expect_tool_failure("HCompV -C config -c err -k data/f0%.usr -q mm -S train.scp",
                      "ERROR [+2019]  HCompV: ReportOutput: Unrecognisable output flag setting: mm");
  expect_tool_failure("HCompV -C config -c err -k data/f0%.usr -p x% -S train.scp",
                      "ERROR [+2039]  HCompV: ExportNMV: path pattern matching failure");
  expect_tool_failure("HCompV -C config -c err -k nopercent -S train.scp",
                      "ERROR [+2019]  HCompV: Speaker mask invalid");
}
