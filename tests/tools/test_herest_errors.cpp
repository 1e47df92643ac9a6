// HERest's error paths: utterances that cannot be aligned are warned about
// (HTK 3.4.1's messages) and skipped; missing label files, labels not in
// the HMM list and accumulator files of another model set stop the tool
// with a clear error and no output.
#include <gtest/gtest.h>

#include "htkio/base/files.h"
#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string herest(const std::string& args) {
  return tool("HERest") + " -T 1 -C config -m 1 " + args;
}

const std::string kHmm2 = golden("htk/hmm2/hmmdefs");

}  // namespace

// 200 nine-state models cannot fit in 770 frames (HTK prints the same).
TEST(HERestErrors, TooFewFramesIsWarnedAndSkipped) {
  TempDir d;
  setup_recipe_dir(d);
  std::string mlf = "#!MLF!#\n\"*/u1_train_001.lab\"\n";
  for (int i = 0; i < 200; ++i) mlf += "PoS\n";
  spit(d / "bad.mlf", mlf + ".\n");
  run("mkdir out", d.path());
  RunResult r = run(herest("-I bad.mlf -I corpus/ref.mlf -t 250 -S train.scp -H " + kHmm2 +
                           " -M out models.lst"),
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(" Processing Data: u1_train_001.usr; Label u1_train_001.lab\n"
                       " Unable to traverse 1800 states in 770 frames\n"
                       " WARNING [-7324]  StepBack: File corpus/data/u1_train_001.usr - bad data "
                       "or over pruning\n in HERest\n"
                       " Processing Data: u1_train_002.usr"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" 1 of 12 utterances could not be aligned and were skipped\n"),
            std::string::npos);
  EXPECT_NE(r.out.find("total frames seen          = 6.516000e+03"), std::string::npos) << r.out;
  EXPECT_TRUE(ghtk::file_exists(d / "out/hmmdefs"));
}

// A beam too narrow for any path: HTK's retries, then the warning.
TEST(HERestErrors, BeamTooNarrowRetriesThenSkips) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir out && head -1 train.scp > one.scp", d.path());
  RunResult r = run(herest("-I corpus/ref.mlf -t 1 1 3 -S one.scp -H " + kHmm2 +
                           " -M out models.lst"),
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Pruning-On[1.0 1.0 3.0]\n"
                       " Processing Data: u1_train_001.usr; Label u1_train_001.lab\n"
                       "Retrying Beta pass at   2.0\n"
                       "Retrying Beta pass at   3.0\n"
                       " No path found in beta pass\n"
                       " WARNING [-7324]  StepBack: File corpus/data/u1_train_001.usr - bad data "
                       "or over pruning\n in HERest\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" WARNING [-2331]  UpdateModels: PE[1] copied: only 0 egs\n in HERest\n"),
            std::string::npos);
  EXPECT_NE(r.out.find(" 1 of 1 utterances could not be aligned and were skipped\n"),
            std::string::npos);
}

TEST(HERestErrors, MissingLabelFileIsAnError) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir out", d.path());
  RunResult r = run(herest("-S train.scp -H " + kHmm2 + " -M out models.lst"), d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+6510]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("u1_train_001.lab"), std::string::npos) << r.err;
  EXPECT_FALSE(ghtk::file_exists(d / "out/hmmdefs"));
}

TEST(HERestErrors, LabelNotInHmmListIsAnError) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "foo.mlf", "#!MLF!#\n\"*/u1_train_001.lab\"\nSIL\nFOO\nSIL\n.\n");
  run("mkdir out && head -1 train.scp > one.scp", d.path());
  RunResult r = run(herest("-I foo.mlf -S one.scp -H " + kHmm2 + " -M out models.lst"), d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7321]  CreateInsts: Unknown label FOO"), std::string::npos)
      << r.err;
  EXPECT_FALSE(ghtk::file_exists(d / "out/hmmdefs"));
}

TEST(HERestErrors, AccumulatorsOfAnotherModelSetAreRefused) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir acc out && head -2 train.scp > one.scp", d.path());
  ASSERT_EQ(run(herest("-I corpus/ref.mlf -p 1 -S one.scp -H " + kHmm2 + " -M acc models.lst"),
                d.path())
                .status,
            0);
  ASSERT_TRUE(ghtk::file_exists(d / "acc/HER1.acc"));
  RunResult r = run(herest("-p 0 -H " + golden("htk/hmm3/hmmdefs") +
                           " -M out models.lst acc/HER1.acc"),
                    d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7351]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("acc/HER1.acc was made with another model set"), std::string::npos) << r.err;
  EXPECT_FALSE(ghtk::file_exists(d / "out/hmmdefs"));
  // Not an accumulator file at all.
  spit(d / "junk.acc", "hello");
  r = run(herest("-p 0 -H " + kHmm2 + " -M out models.lst junk.acc"), d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7350]"), std::string::npos) << r.err;
  EXPECT_FALSE(ghtk::file_exists(d / "out/hmmdefs"));
}

TEST(HERestErrors, UnknownUpdateFlag) {
  TempDir d;
  setup_recipe_dir(d);
  RunResult r = run(herest("-u tmq -I corpus/ref.mlf -S train.scp -H " + kHmm2 + " models.lst"),
                    d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+2320]  SetuFlags: Unknown update flag q"), std::string::npos)
      << r.err;
}

// The -s statistics are put in place only with the models: when the models
// cannot be saved (no output directory), neither file is left.
TEST(HERestErrors, FailedSaveLeavesNoStatistics) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "one.scp", "corpus/data/u1_train_001.usr\n");
  RunResult r = run(herest("-I corpus/ref.mlf -s stats -S one.scp -H " + kHmm2 +
                           " -M nosuch models.lst"),
                    d.path());
  EXPECT_EQ(r.status, 7011 % 256) << r.err;
  EXPECT_FALSE(ghtk::file_exists(d / "stats"));
  EXPECT_EQ(run("ls | grep -c tmp", d.path()).out, "0\n");
}
