// HERest against HTK 3.4.1's golden recipe: one iteration from hmm2 gives
// hmm3 (models, stats, log prob), eight give hmm10 (and the per-iteration
// log probs of herest_logprob.txt); -p shards and -N threads give the
// same bytes as one run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/support/hmm_compare.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

std::string herest_cmd(const std::string& in_mmf, const std::string& out_dir,
                       const std::string& extra = "") {
  return tool("HERest") + " -T 1 -C config -I corpus/ref.mlf -t 250 150 1000 -m 1 " + extra +
         " -S train.scp -H " + in_mmf + " -M " + out_dir + " models.lst";
}

double logprob_of(const std::string& out) {
  const std::string key = "average log prob per frame = ";
  const size_t p = out.find(key);
  if (p == std::string::npos) return NAN;
  return std::atof(out.c_str() + p + key.size());
}

// Golden -s file: index, name, examples, state occupations.
void compare_stats(const std::string& ours, const std::string& theirs) {
  std::istringstream a(ours), b(theirs);
  std::string la, lb;
  int lines = 0;
  while (std::getline(b, lb)) {
    ASSERT_TRUE(static_cast<bool>(std::getline(a, la))) << "missing stats line " << lb;
    std::istringstream fa(la), fb(lb);
    std::string ia, ib, na, nb;
    int ea, eb;
    fa >> ia >> na >> ea;
    fb >> ib >> nb >> eb;
    EXPECT_EQ(ia, ib);
    EXPECT_EQ(na, nb);
    EXPECT_EQ(ea, eb) << na;
    double x, y;
    while (fb >> y) {
      ASSERT_TRUE(static_cast<bool>(fa >> x)) << la;
      EXPECT_TRUE(close_rel(x, y, 1e-4, 1e-3)) << na << ": " << x << " vs " << y;
    }
    ++lines;
  }
  EXPECT_EQ(lines, 17);
}

}  // namespace

TEST(HERestGolden, OneIterationGivesHmm3) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir hmm3", d.path());
  RunResult r = run(herest_cmd(golden("htk/hmm2/hmmdefs"), "hmm3", "-s hmm3/stats"), d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // HTK's log: per-utterance lines and the summary.
  const std::string log = slurp(golden("htk/logs/HERest_hmm3.log"));
  for (const char* line :
       {" Processing Data: u1_train_001.usr; Label u1_train_001.lab\n",
        " Utterance prob per frame = 7.174304e+01\n", " Utterance prob per frame = 7.712499e+01\n",
        "Total 2202 floored variance elements in 141 different mixes\n",
        "Saving hmm's to dir hmm3\n", "Pruning-On[250.0 150.0 1000.0]\n",
        "17 Logical/17 Physical Models Loaded, VecSize=33\n",
        "     - total frames seen          = 7.286000e+03\n"}) {
    ASSERT_NE(log.find(line), std::string::npos) << line;
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n--- ours:\n" << r.out;
  }
  EXPECT_NEAR(logprob_of(r.out), 74.79827, 74.79827 * 1e-6);
  HmmSet ours = load_mmf(d / "hmm3/hmmdefs", d / "models.lst");
  HmmSet htk = load_mmf(golden("htk/hmm3/hmmdefs"), d / "models.lst");
  double worst = 0;
  EXPECT_EQ(compare_sets(ours, htk, 1e-4, 1e-6, &worst), 0);
  std::printf("hmm3 worst relative difference %.3g\n", worst);
  compare_stats(slurp(d / "hmm3/stats"), slurp(golden("htk/hmm3/stats")));
}

TEST(HERestGolden, EightIterationsGiveHmm10) {
  TempDir d;
  setup_recipe_dir(d);
  std::ifstream lp(golden("htk/herest_logprob.txt"));
  std::string line;
  std::getline(lp, line);  // header
  std::string prev = golden("htk/hmm2/hmmdefs");
  for (int it = 1; it <= 8; ++it) {
    const std::string out = "hmm" + std::to_string(it + 2);
    run("mkdir " + out, d.path());
    RunResult r = run(herest_cmd(prev, out), d.path());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    std::getline(lp, line);
    std::istringstream f(line);
    int n;
    std::string dir;
    double expected;
    f >> n >> dir >> expected;
    ASSERT_EQ(dir, out);
    EXPECT_NEAR(logprob_of(r.out), expected, std::fabs(expected) * 1e-5) << "iteration " << it;
    prev = out + "/hmmdefs";
  }
  HmmSet ours = load_mmf(d / "hmm10/hmmdefs", d / "models.lst");
  HmmSet htk = load_mmf(golden("htk/hmm10/hmmdefs"), d / "models.lst");
  double worst = 0;
  EXPECT_EQ(compare_sets(ours, htk, 1e-4, 1e-6, &worst), 0);
  std::printf("hmm10 worst relative difference %.3g\n", worst);
}

// -p N shards merged with -p 0 give exactly the single run's models.
TEST(HERestParallel, ShardsMergeToSingleRunBytes) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir single acc merged && head -5 train.scp > s1.scp && tail -n +6 train.scp > s2.scp",
      d.path());
  const std::string in = golden("htk/hmm2/hmmdefs");
  ASSERT_EQ(run(herest_cmd(in, "single", "-s single/stats"), d.path()).status, 0);
  for (int p = 1; p <= 2; ++p) {
    RunResult r = run(tool("HERest") + " -T 1 -C config -I corpus/ref.mlf -t 250 150 1000 -m 1 -p " +
                          std::to_string(p) + " -S s" + std::to_string(p) + ".scp -H " + in +
                          " -M acc models.lst",
                      d.path());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Parallel-Mode[" + std::to_string(p) + "] System is PLAIN"),
              std::string::npos);
    EXPECT_EQ(r.out.find("Saving hmm's"), std::string::npos);
  }
  RunResult r = run(tool("HERest") + " -T 1 -C config -m 1 -p 0 -s merged/stats -H " + in +
                        " -M merged models.lst acc/HER2.acc acc/HER1.acc",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NEAR(logprob_of(r.out), 74.79827, 74.79827 * 1e-6);
  EXPECT_EQ(slurp(d / "merged/hmmdefs"), slurp(d / "single/hmmdefs"));
  EXPECT_EQ(slurp(d / "merged/stats"), slurp(d / "single/stats"));
}

// Threads change nothing in the output.
TEST(HERestThreads, SameBytesForAnyThreadCount) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir j1 j2 j3", d.path());
  const std::string in = golden("htk/hmm2/hmmdefs");
  std::string out1;
  for (int j = 1; j <= 3; ++j) {
    RunResult r = run(herest_cmd(in, "j" + std::to_string(j), "-N " + std::to_string(j)),
                      d.path());
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    std::string out = r.out;
    const std::string dir = "dir j" + std::to_string(j);
    out.replace(out.find(dir), dir.size(), "dir jN");
    if (j == 1) out1 = out;
    else EXPECT_EQ(out, out1) << "trace output differs with -N " << j;
  }
  EXPECT_EQ(slurp(d / "j2/hmmdefs"), slurp(d / "j1/hmmdefs"));
  EXPECT_EQ(slurp(d / "j3/hmmdefs"), slurp(d / "j1/hmmdefs"));
}

// Tee models (an entry->exit transition), made with our HHEd. The log
// prob per frame is HTK 3.4.1's for the same models and data; two tee
// models in a row are refused as HTK refuses them.
TEST(HERestGolden, TeeModels) {
  TempDir d;
  setup_recipe_dir(d);
  run("mkdir tee tee2 out", d.path());
  spit(d / "tee.hed", "AT 1 7 0.3 {GARB.transP}\n");
  spit(d / "tee2.hed", "AT 1 7 0.3 {GARB.transP}\nAT 1 11 0.2 {REL.transP}\n");
  for (const char* t : {"tee", "tee2"})
    ASSERT_EQ(run(tool("HHEd") + " -H " + golden("htk/hmm10/hmmdefs") + " -M " + t + " " + t +
                      ".hed models.lst",
                  d.path())
                  .status,
              0);
  RunResult r = run(herest_cmd("tee/hmmdefs", "out"), d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NEAR(logprob_of(r.out), 75.79572, 75.79572 * 1e-6);
  r = run(herest_cmd("tee2/hmmdefs", "out"), d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+7332]  CreateInsts: Cannot have successive Tee models"),
            std::string::npos)
      << r.err;
}
