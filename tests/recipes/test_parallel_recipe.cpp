// The sharded-training recipe on one machine (recipes/parallel/
// herest_sharded.sh): the list split over processes and merged gives the
// same model bytes as one HERest run, whatever the paths hold; a failed
// shard stops the others. The Slurm recipe: test_slurm_recipe.cpp.
#include <gtest/gtest.h>

#include "htkio/base/files.h"
#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

const std::string kOpts = "-C config -I corpus/ref.mlf -t 250 150 1000 -m 1 -s stats -H " +
                          golden("htk/hmm2/hmmdefs");

void single_run(const TempDir& d) {
  run("mkdir single", d.path());
  RunResult r = run(tool("HERest") + " " + kOpts + " -S train.scp -M single models.lst", d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
}

}  // namespace

TEST(HERestRecipe, XargsShardsEqualSingleRun) {
  TempDir d;
  setup_recipe_dir(d);
  single_run(d);
  const std::string stats_single = slurp(d / "stats");
  RunResult r = run("HEREST=" + tool("HERest") + " " + source("recipes/parallel/herest_sharded.sh") +
                        " -n 5 -P 2 -S train.scp -M sharded " + kOpts + " models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(file_exists(d / "sharded/shards/HER5.acc"));
  EXPECT_EQ(slurp(d / "sharded/hmmdefs"), slurp(d / "single/hmmdefs"));
  EXPECT_EQ(slurp(d / "stats"), stats_single);
}

// Spaces and quotes in the list's, the output's and HERest's paths.
TEST(HERestRecipe, AwkwardPathsAreSafe) {
  TempDir d;
  setup_recipe_dir(d);
  single_run(d);
  run("mkdir \"in put's\" \"my bin\" && cp train.scp \"in put's/\" && ln -s " + tool_dir() +
          "/HERest \"my bin/HERest\"",
      d.path());
  RunResult r = run("HEREST=\"$PWD/my bin/HERest\" " + source("recipes/parallel/herest_sharded.sh") +
                        " -n 3 -S \"in put's/train.scp\" -M \"out dir's\" " + kOpts + " models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(slurp(d / "out dir's/hmmdefs"), slurp(d / "single/hmmdefs"));
}

TEST(HERestRecipe, ShardingFailureIsReported) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "bad.mlf", "#!MLF!#\n\"*/u1_train_003.lab\"\nSIL\nNOSUCH\nSIL\n.\n");
  RunResult r = run("HEREST=" + tool("HERest") + " " + source("recipes/parallel/herest_sharded.sh") +
                        " -n 3 -S train.scp -M sharded -I bad.mlf " + kOpts + " models.lst",
                    d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Unknown label NOSUCH"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(d / "sharded/hmmdefs"));
}

// Shard 1 fails once shards 2 and 3 run, which would run for a minute: they
// are stopped (and waited for) before the script exits with shard 1's status.
TEST(HERestRecipe, FailedShardStopsTheOthers) {
  TempDir d;
  setup_recipe_dir(d);
  spit(d / "fake_herest", R"sh(#!/bin/sh
while [ $# -gt 0 ]; do [ "$1" = -p ] && shard=$2; shift; done
if [ "$shard" = 1 ]; then
  until [ "$(cat pids 2>/dev/null | wc -l)" -ge 2 ]; do sleep 0.05; done
  echo "shard 1 broke" >&2; exit 3
fi
echo $$ >> pids
exec sleep 60
)sh");
  run("chmod +x fake_herest", d.path());
  RunResult r = run("HEREST=./fake_herest " + source("recipes/parallel/herest_sharded.sh") +
                        " -n 3 -S train.scp -M sharded models.lst",
                    d.path());
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("shard 1 failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shard 1 broke"), std::string::npos) << r.err;
  EXPECT_EQ(run("wc -l < pids", d.path()).out, "2\n");
  RunResult alive = run("for p in $(cat pids 2>/dev/null); do kill -0 $p 2>/dev/null && echo $p; done; true",
                        d.path());
  EXPECT_EQ(alive.out, "");
}

// A previous run's models are removed first: a failed rerun leaves none.
TEST(HERestRecipe, StaleModelsAreRemoved) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir sharded && echo old > sharded/hmmdefs", d.path());
  spit(d / "bad.mlf", "#!MLF!#\n\"*/u1_train_003.lab\"\nSIL\nNOSUCH\nSIL\n.\n");
  RunResult r = run("HEREST=" + tool("HERest") + " " + source("recipes/parallel/herest_sharded.sh") +
                        " -n 2 -S train.scp -M sharded -I bad.mlf " + kOpts + " models.lst",
                    d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(file_exists(d / "sharded/hmmdefs"));
}

TEST(HERestRecipe, ShardCountMustBePositive) {
  TempDir d;
  setup_recipe_dir(d);
  for (const char* n : {"0", "-2", "x"}) {
    RunResult r = run(source("recipes/parallel/herest_sharded.sh") + " -n " + n +
                          " -S train.scp -M sharded models.lst",
                      d.path());
    EXPECT_EQ(r.status, 2) << n;
    EXPECT_NE(r.err.find("positive number of shards"), std::string::npos) << r.err;
  }
}
