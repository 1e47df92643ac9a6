// recipes/parallel/herest_slurm.sh on a real one-node Slurm cluster
// (slurm_cluster.sh: munged, slurmctld and slurmd from Debian's slurm-wlm
// and munge, state in a temporary directory): four shards merged give the
// same model bytes as one HERest run, with awkward paths; a failed shard
// is reported and the merge job is not left pending.
#include <gtest/gtest.h>

#include "htkio/base/files.h"
#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

const std::string kOpts = "-C config -I corpus/ref.mlf -t 250 150 1000 -m 1 -H " +
                          golden("htk/hmm2/hmmdefs");

class SlurmRecipe : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (run("command -v slurmctld && command -v slurmd && command -v munged && command -v sbatch")
            .status != 0) {
      skip_reason_ = new std::string(
          "Slurm is not installed here (Debian packages slurm-wlm and munge; ./run installs them "
          "when it can): the real-cluster test of herest_slurm.sh is skipped");
      return;
    }
    cluster_ = new TempDir;
    RunResult r = run(source("tests/recipes/slurm_cluster.sh") + " start " + cluster_->path());
    start_error_ = new std::string(r.status == 0 ? "" : r.out + r.err);
  }
  static void TearDownTestSuite() {
    if (cluster_) run(source("tests/recipes/slurm_cluster.sh") + " stop " + cluster_->path());
    delete cluster_;
    delete skip_reason_;
    delete start_error_;
    cluster_ = nullptr, skip_reason_ = start_error_ = nullptr;
  }
  void SetUp() override {
    if (skip_reason_) GTEST_SKIP() << *skip_reason_;
    ASSERT_EQ(*start_error_, "") << "the one-node Slurm cluster did not start";
    setup_recipe_dir(dir_);
  }
  RunResult slurm(const std::string& command) {
    return run("export SLURM_CONF=" + cluster_->path() + "/slurm.conf; " + command, dir_.path());
  }
  std::string recipe() const { return source("recipes/parallel/herest_slurm.sh"); }

  TempDir dir_;
  static TempDir* cluster_;
  static std::string* skip_reason_;
  static std::string* start_error_;
};

TempDir* SlurmRecipe::cluster_ = nullptr;
std::string* SlurmRecipe::skip_reason_ = nullptr;
std::string* SlurmRecipe::start_error_ = nullptr;

TEST_F(SlurmRecipe, FourShardsEqualOneRun) {
  RunResult single = run("mkdir single && HERest " + kOpts + " -S train.scp -M single models.lst",
                         dir_.path());
  ASSERT_EQ(single.status, 0) << single.err;
  run("mkdir \"in put's\" \"my bin\" \"out dir's\" && cp train.scp \"in put's/\" && ln -s " +
          tool_dir() + "/HERest \"my bin/HERest\" && echo stale > \"out dir's/hmmdefs\"",
      dir_.path());
  RunResult r = slurm("HEREST=\"$PWD/my bin/HERest\" THREADS=1 " + recipe() +
                      " -n 4 -S \"in put's/train.scp\" -M \"out dir's\" --wait " + kOpts +
                      " models.lst");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("merge job"), std::string::npos) << r.out;
  for (int i = 1; i <= 4; ++i)
    EXPECT_TRUE(file_exists(dir_ / ("out dir's/shards/HER" + std::to_string(i) + ".acc"))) << i;
  EXPECT_EQ(slurp(dir_ / "out dir's/hmmdefs"), slurp(dir_ / "single/hmmdefs"));
}

TEST_F(SlurmRecipe, FailedShardIsReportedAndMergeDoesNotWait) {
  spit(dir_ / "bad.mlf", "#!MLF!#\n\"*/u1_train_003.lab\"\nSIL\nNOSUCH\nSIL\n.\n");
  RunResult r = slurm("HEREST=" + tool_dir() + "/HERest " + recipe() +
                      " -n 3 -S train.scp -M out --wait -I bad.mlf " + kOpts + " models.lst");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.err.find("failed (exit"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out/shards/log."), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir_ / "out/hmmdefs"));
  RunResult queue = slurm("squeue -h -o '%i %T %r'");
  EXPECT_EQ(queue.out, "") << "jobs left in the queue";
}

TEST_F(SlurmRecipe, ShardCountIsCheckedAgainstTheCluster) {
  RunResult r = slurm(recipe() + " -n 5000 -S train.scp -M out " + kOpts + " models.lst");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("MaxArraySize is 1001"), std::string::npos) << r.err;
}

}  // namespace
