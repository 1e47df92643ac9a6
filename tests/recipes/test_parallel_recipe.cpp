// The sharded-training recipes (recipes/parallel): the list split over
// processes and merged gives the same model bytes as one HERest run.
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

// The Slurm template, run through a stand-in sbatch that executes each
// array task and then the merge job in order.
TEST(HERestRecipe, SlurmTemplateEqualsSingleRun) {
  TempDir d;
  setup_recipe_dir(d);
  single_run(d);
  run("mkdir bin", d.path());
  spit(d / "bin/sbatch", R"(#!/bin/sh
wrap=""; array=""
for a in "$@"; do
  case "$a" in
    --wrap=*) wrap=${a#--wrap=} ;;
    --array=*) array=${a#--array=} ;;
  esac
done
if [ -n "$array" ]; then
  for i in $(seq ${array%-*} ${array#*-}); do SLURM_ARRAY_TASK_ID=$i sh -c "$wrap" > /dev/null || exit 1; done
else
  sh -c "$wrap" > /dev/null || exit 1
fi
echo 42
)");
  run("chmod +x bin/sbatch", d.path());
  RunResult r = run("PATH=" + d.path() + "/bin:$PATH HEREST=" + tool("HERest") + " THREADS=2 " +
                        source("recipes/parallel/herest_slurm.sh") +
                        " -n 4 -S train.scp -M slurm " + kOpts + " models.lst",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("submitted accumulation array 42"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(d / "slurm/hmmdefs"), slurp(d / "single/hmmdefs"));
}
