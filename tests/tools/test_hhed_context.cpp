// HHEd's context-dependent commands against HTK 3.4.1 on HTKDemo's models
// (tests/golden/context): CL from monophones with tied structures; RO with
// stats, QS, TB per phone and state, AU of unseen triphones, CO and ST,
// and TC, give HTK's MMF, tied list, trees file and traces byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string context(const std::string& rel) { return source("tests/golden/context/" + rel); }

// A scratch directory with the inputs as `in` and empty output directories
// named as in commands.txt.
void setup(const TempDir& d) {
  run("ln -s " + context("in") + " in && mkdir -p htk/cl htk/tb", d.path());
}

void expect_same_file(const TempDir& d, const std::string& rel) {
  EXPECT_EQ(slurp(d / rel), slurp(context(rel))) << rel;
}

// Runs `HHEd args` in a scratch directory with the inputs and output
// directory out (htk/<name>): HTK's log, and HTK's bytes in each file.
void expect_hhed_as_htk(const std::string& args, const std::string& out,
                        std::initializer_list<const char*> files) {
  TempDir d;
  setup(d);
  run("mkdir -p " + out, d.path());
  RunResult r = run(tool("HHEd") + " " + args, d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, slurp(context(out + "/log")));
  for (const char* f : files) expect_same_file(d, out + "/" + f);
}

}  // namespace

TEST(HHEdContext, CloneToTriphonesAsHtk) {
  expect_hhed_as_htk("-T 1 -d in/mono -M htk/cl in/cl.hed in/bcplist", "htk/cl", {"newMacros"});
}

TEST(HHEdContext, TreeClusteringAndUnseenTriphonesAsHtk) {
  expect_hhed_as_htk("-T 1 -B -H in/tri.mmf -M htk/tb in/tree.hed in/contDepList", "htk/tb",
                     {"tri.mmf", "tiedlist", "trees"});
}

// HTKDemo's triTiedState.hed (TC per phone and state) with RO's outlier
// merging and full traces.
TEST(HHEdContext, DataDrivenClusteringAsHtk) {
  expect_hhed_as_htk("-T 1 -B -H in/tri.mmf -M htk/tc in/tc.hed in/contDepList", "htk/tc",
                     {"tri.mmf"});
}

TEST(HHEdContext, MakeItemsIntoMacrosAsHtk) {
  expect_hhed_as_htk("-T 7 -d in/mono -M htk/mm in/mm.hed in/bcplist", "htk/mm", {"newMacros"});
}

// FC (a ~v macro becomes ~i, gConsts as HTK's CovDet) and SK.
TEST(HHEdContext, FullCovariancesAndSampleKindAsHtk) {
  expect_hhed_as_htk("-T 7 -d in/mono -M htk/fc in/fc.hed in/bcplist", "htk/fc", {"newMacros"});
}

// LT of a trees file ST wrote, then AU synthesises the unseen triphones.
TEST(HHEdContext, LoadedTreesAddUnseenAsHtk) {
  expect_hhed_as_htk("-T 1 -B -H in/clustered.mmf -M htk/lt in/lt.hed in/contDepList", "htk/lt",
                     {"clustered.mmf", "tiedlist"});
}

// SS: standard widths, the energies gathered into stream 3, the variance
// floor split too; SU: widths given.
TEST(HHEdContext, SplitIntoStreamsAsHtk) {
  expect_hhed_as_htk("-T 1 -H in/vFloors -d in/mono -M htk/ss in/ss.hed in/bcplist 2>&1", "htk/ss",
                     {"vFloors"});
  expect_hhed_as_htk("-T 1 -d in/mono -M htk/su in/su.hed in/bcplist", "htk/su", {"newMacros"});
}

// SW: means padded with 0, variances with 1; a grown macro is written out
// in full as HTK's purge leaves it; the variance floor padded with 0.
TEST(HHEdContext, StreamWidthAsHtk) {
  expect_hhed_as_htk("-T 7 -H in/vFloors -d in/mono -M htk/sw in/sw.hed in/bcplist 2>&1", "htk/sw",
                     {"vFloors"});
}

// UF: what editing makes goes to the file UF names.
TEST(HHEdContext, UseFileAsHtk) {
  expect_hhed_as_htk("-T 7 -H in/vFloors -d in/mono -M htk/uf in/uf.hed in/bcplist 2>&1", "htk/uf",
                     {"vFloors", "extra.mmf"});
}

// RM: a model's first mean subtracted from every Gaussian's (a tied mean
// twice, as HTK).
TEST(HHEdContext, RemoveMeansAsHtk) {
  expect_hhed_as_htk("-T 7 -d in/mono -M htk/rm in/rm.hed in/bcplist", "htk/rm", {"newMacros"});
}

// HTK's DoEdit: TR's level holds while the next command repeats (SH in
// between) and the -T level is back for the next command.
TEST(HHEdContext, TraceLevelScopeAsHtk) {
  expect_hhed_as_htk("-T 1 -B -H in/tri.mmf -M htk/tr in/tr.hed in/contDepList", "htk/tr",
                     {"tiedlist"});
}

TEST(HHEdContext, CloneOfAnUnknownBasePhoneIsAnError) {
  TempDir d;
  setup(d);
  spit(d / "list", "X-Y+Z\n");
  spit(d / "cl.hed", "CL list\n");
  RunResult r = run(tool("HHEd") + " -d in/mono -M htk/cl cl.hed in/bcplist", d.path());
  EXPECT_EQ(r.status, 2635 % 256);
  EXPECT_NE(r.err.find("ERROR [+2635]  FindBaseModel: No Base Model Y for X-Y+Z"),
            std::string::npos)
      << r.err;
}

TEST(HHEdContext, TreeBuildingNeedsStats) {
  TempDir d;
  setup(d);
  spit(d / "tb.hed", "QS 'L_C' {C-*}\nTB 5.0 C2_ {(C,*-C+*).state[2]}\n");
  RunResult r = run(tool("HHEd") + " -H in/tri.mmf -M htk/tb tb.hed in/contDepList", d.path());
  EXPECT_EQ(r.status, 2655 % 256);
  EXPECT_NE(r.err.find("ERROR [+2655]  TreeBuildCommand: No stats loaded - use LS command"),
            std::string::npos)
      << r.err;
}

TEST(HHEdContext, MissingStatsFileIsHtksError) {
  TempDir d;
  setup(d);
  spit(d / "ls.hed", "LS nosuch\n");
  RunResult r = run(tool("HHEd") + " -H in/tri.mmf -M htk/tb ls.hed in/contDepList", d.path());
  EXPECT_EQ(r.status, 7210 % 256);
  EXPECT_NE(r.err.find("  ERROR [+5010]  InitSource: Cannot open source file nosuch\n"
                       "  ERROR [+7210]  LoadStatsFile: Can't open file nosuch\n"),
            std::string::npos)
      << r.err;
}

// KEEPDISTINCT: one file per model, and (HTK's FixOrphanMacros counting
// the models CL deleted) a newMacros holding only the global options; -D
// shows every entry seen, HHEd having initialised HParm.
TEST(HHEdContext, CloneKeepingModelsDistinctAsHtk) {
  TempDir d;
  setup(d);
  run("mkdir -p htk/cl_kd", d.path());
  RunResult r = run(tool("HHEd") + " -D -C in/keepdistinct.conf -d in/mono -M htk/cl_kd "
                                   "in/cl_only.hed in/bcplist",
                    d.path());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, slurp(context("htk/cl_kd/log")));
  expect_same_file(d, "htk/cl_kd/newMacros");
  expect_same_file(d, "htk/cl_kd/C-V+N");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(d / "htk/cl_kd")) files += e.is_regular_file();
  EXPECT_EQ(files, 15);  // 14 models and newMacros
}
