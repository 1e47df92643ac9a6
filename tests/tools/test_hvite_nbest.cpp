// HVite N-best recognition (-n i N) and lattice output (-z, -q) against
// HTK 3.4.1: tests/golden/nbest/htk holds what HTK wrote running
// tests/golden/nbest/commands.txt; the same commands with our HVite must
// write the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string expected(const std::string& rel) {
  return slurp(source("tests/golden/nbest/htk/" + rel));
}

std::vector<std::string> commands() {
  std::ifstream in(source("tests/golden/nbest/commands.txt"));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// A directory laid out as the one HTK ran the commands in.
struct NBestDir {
  TempDir tmp;
  NBestDir() {
    std::string h = golden("htk");
    for (const char* f : {"config", "hmm10", "dict", "grasp.slf", "models.lst", "test.scp"})
      run("ln -s " + h + "/" + f + " " + f, tmp.path());
    run("ln -s " + golden("corpus") + " corpus", tmp.path());
    spit(tmp / "one.scp", "corpus/data/u2_test_001.usr\n");
    spit(tmp / "hmmdefs_sp", golden_models_with_sp());
    spit(tmp / "models_sp.lst", slurp(h + "/models.lst") + "sp\n");
    spit(tmp / "dict_sp", slurp(source("tests/golden/nbest/input/dict_sp")));
    spit(tmp / "grasp_lm.slf", slurp(source("tests/golden/nbest/input/grasp_lm.slf")));
    spit(tmp / "loops.slf", slurp(source("tests/golden/nbest/input/loops.slf")));
    spit(tmp / "flm.cfg", "HNET: FACTORLM = T\n");
    run("mkdir -p out/lat out/fa out/al out/sp", tmp.path());
  }
  // Line n (from 1) of commands.txt with our HVite, plus extra options.
  RunResult command(size_t n, const std::string& extra = "") const {
    std::string line = commands().at(n - 1);
    line.replace(0, 5, tool("HVite") + " " + extra);
    return run(line, tmp.path());
  }
  std::string out(const std::string& rel) const { return slurp(tmp / ("out/" + rel)); }
  // Each output file as HTK wrote it.
  void expect_as_htk(std::initializer_list<const char*> files) const {
    for (const char* f : files) EXPECT_EQ(out(f), expected(f)) << f;
  }
  // Line n of commands.txt writes HTK's files (and prints HTK's -T 1 log).
  RunResult expect_command_as_htk(size_t n, std::initializer_list<const char*> files,
                                  const std::string& log = "") const {
    RunResult r = command(n);
    EXPECT_EQ(r.status, 0) << r.err;
    expect_as_htk(files);
    if (!log.empty()) {
      EXPECT_EQ(r.out, expected(log));
    }
    return r;
  }
};

}  // namespace

TEST(HViteNBest, ListsAndLogAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(1, {"nbest.mlf"}, "cmd1.log");
}

TEST(HViteNBest, LatticesAndTheirBestPathAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(2, {"lat.mlf", "lat/u2_test_001.lat", "lat/u1_test_003.lat"});
}

TEST(HViteNBest, AlignedLatticeWithChosenFieldsAsHtk) {
  NBestDir d;
  RunResult r = d.expect_command_as_htk(3, {"fa.mlf", "fa/u2_test_001.lat"});
  // Lattices and N > 1: only the best transcription is written, as HTK warns.
  EXPECT_NE(r.out.find("WARNING [-3230]  HVite: Performing nbest recognition with 1-best and "
                       "lattices output"),
            std::string::npos)
      << r.out;
}

TEST(HViteNBest, ForcedAlignmentLatticeAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(4, {"al.mlf", "al/u2_test_001.lat"});
}

TEST(HViteNBest, TeeModelsVariantsTagsAndLmScoresAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(5, {"sp.mlf"}, "cmd5.log");
  d.expect_command_as_htk(6, {"sp_lat.mlf", "sp/u2_test_001.lat"});
}

// Many equally worded paths: HTK's list-based A* search is slow here;
// ours gives the same lists at once.
TEST(HViteNBest, ListsWithManyDuplicatePathsAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(7, {"loops.mlf"}, "cmd7.log");
}

// HNET: FACTORLM moves each word's LM score inside the word: other
// pruning, other paths and scores, as HTK.
TEST(HViteNBest, FactoredLmScoresAsHtk) {
  NBestDir d;
  d.expect_command_as_htk(8, {"flm.mlf"}, "cmd8.log");
  // The same command without the setting gives other output.
  std::string line = commands().at(7);
  line.replace(line.find(" -C flm.cfg"), 11, "");
  line.replace(0, 5, tool("HVite"));
  RunResult plain = run(line, d.tmp.path());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(d.out("flm.mlf"), expected("flm.mlf"));
}

TEST(HViteNBest, ThreadsGiveIdenticalListsAndLattices) {
  NBestDir d;
  ASSERT_EQ(d.command(2).status, 0);
  run("mv out/lat one && mv out/lat.mlf one.mlf && mkdir out/lat", d.tmp.path());
  RunResult r = d.command(2, "-N 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("lat.mlf"), slurp(d.tmp / "one.mlf"));
  for (const char* f : {"u1_test_001", "u1_test_002", "u1_test_003", "u2_test_001", "u2_test_002",
                        "u2_test_003"})
    EXPECT_EQ(d.out(std::string("lat/") + f + ".lat"),
              slurp(d.tmp / (std::string("one/") + f + ".lat")))
        << f;
}

// HTK writes lattices only when decoding with several tokens; we say so.
TEST(HViteNBest, LatticesNeedSeveralTokens) {
  NBestDir d;
  RunResult r = run(tool("HVite") +
                        " -C config -H hmm10/hmmdefs -S one.scp -l out/lat -z lat -w grasp.slf dict "
                        "models.lst",
                    d.tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("WARNING [-3230]  HVite: lattices (-z) need several tokens"),
            std::string::npos)
      << r.out;
  EXPECT_NE(run("test -e out/lat/u2_test_001.lat", d.tmp.path()).status, 0);
  EXPECT_EQ(run("test -e out/lat/u2_test_001.rec", d.tmp.path()).status, 0);
}

// A lattice that cannot be written stops HVite before any MLF is left.
TEST(HViteNBest, UnwritableLatticeIsAnError) {
  NBestDir d;
  RunResult r = run(tool("HVite") +
                        " -C config -H hmm10/hmmdefs -S one.scp -i out/x.mlf -l out/missing -z lat "
                        "-n 2 -w grasp.slf dict models.lst",
                    d.tmp.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3211]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out/missing/u2_test_001.lat"), std::string::npos) << r.err;
  EXPECT_EQ(run("ls out", d.tmp.path()).out, "al\nfa\nlat\nsp\n");
}
