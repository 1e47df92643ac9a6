// HLStats end to end against HTK 3.4.1 (tests/golden/hlstats): statistics
// printouts, covering lists, matrix and back-off bigrams, traces; HTK's
// errors; and our HBuild reading our bigrams into HTK's networks.
#include <gtest/gtest.h>

#include "tests/support/testing.h"
#include "tests/tools/golden_runs.h"

using namespace ghtk::test;

TEST(HLStatsTool, OutputsMatchHtk) { expect_golden_outputs("hlstats"); }

TEST(HLStatsTool, ErrorsAsHtk) { expect_golden_errors("hlstats"); }

TEST(HLStatsTool, HBuildReadsTheBigramsAsHtkDoes) {
  const std::string htk = source("tests/golden/hlstats/htk/");
  TempDir d;
  copy_inputs("hlstats", d);
  ASSERT_EQ(run("HLStats -b bg.arpa -o wlist words.mlf s6.lab", d.path()).status, 0);
  ASSERT_EQ(run("HLStats -b bg.mat wlist words.mlf s6.lab", d.path()).status, 0);
  RunResult n = run("HBuild -n bg.arpa wlist arpa.lat", d.path());
  RunResult m = run("HBuild -m bg.mat wlist mat.lat", d.path());
  EXPECT_EQ(n.status, 0) << n.err;
  EXPECT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(slurp(d / "arpa.lat"), slurp(htk + "arpa/bg.arpa.lat"));
  EXPECT_EQ(slurp(d / "mat.lat"), slurp(htk + "matrix/bg.mat.lat"));
}

// Inputs on which HTK 3.4.1's HLStats crashes: ours warns and goes on, or
// stops with an error.
TEST(HLStatsTool, EmptyLabelFileIsWarnedAbout) {
  TempDir d;
  copy_inputs("hlstats", d);
  spit(d / "e.lab", "");
  RunResult r = run("HLStats -c 0 wlist e.lab", d.path());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" WARNING [-1330]  HLStats: Empty file e.lab in HLStats"), std::string::npos)
      << r.out;
}

TEST(HLStatsTool, UnwritableBigramFileIsAnError) {
  TempDir d;
  copy_inputs("hlstats", d);
  RunResult r = run("HLStats -b nodir/bg wlist words.mlf", d.path());
  EXPECT_EQ(r.status, 8110 % 256);
  EXPECT_NE(r.err.find("nodir/bg"), std::string::npos) << r.err;
}
