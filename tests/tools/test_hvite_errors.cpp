// HVite's error paths: each bad input gives HTK's error (or warning), a
// nonzero exit for errors, and no output file.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>

#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

struct ErrDir {
  TempDir tmp;
  std::string h = golden("htk");
  ErrDir() {
    run("ln -s " + golden("corpus") + " corpus", tmp.path());
    spit(tmp / "one.scp", "corpus/data/u2_test_001.usr\n");
  }
  RunResult hvite(const std::string& opts, const std::string& dict = "",
                  const std::string& list = "", const std::string& config = "") const {
    return run(tool("HVite") + " -C " + (config.empty() ? h + "/config" : config) + " -H " + h +
                   "/hmm10/hmmdefs " + opts + " " + (dict.empty() ? h + "/dict" : dict) + " " +
                   (list.empty() ? h + "/models.lst" : list),
               tmp.path());
  }
  RunResult recognise(const std::string& opts, const std::string& scp, const std::string& dict = "",
                      const std::string& list = "", const std::string& config = "") const {
    return hvite(opts + " -i out.mlf -S " + scp + " -w " + h + "/grasp.slf", dict, list, config);
  }
  // Options, dictionary, HMM list, then the data file on the command line.
  RunResult run_with_data(const std::string& opts) const {
    return run(tool("HVite") + " -C " + h + "/config -H " + h + "/hmm10/hmmdefs " + opts +
                   " -i out.mlf " + h + "/dict " + h + "/models.lst corpus/data/u2_test_001.usr",
               tmp.path());
  }
  bool has_output() const { return run("test -e out.mlf", tmp.path()).status == 0; }
};

// An HTK parameter file of frames x dim values, all = v.
std::string parm_file(int frames, int dim, int16_t kind, float v) {
  ghtk::Observations obs;
  obs.kind = kind;
  obs.sample_period = 100000;
  obs.data = ghtk::FrameMatrix::Constant(frames, dim, v);
  return ghtk::encode_parm_file(obs, false, false, false);
}

}  // namespace

TEST(HViteErrors, WordMissingFromDictionary) {
  ErrDir d;
  spit(d.tmp / "dict", "GARB GARB\nREL REL\nSIL SIL\n");
  RunResult r = d.recognise("", d.tmp / "one.scp", d.tmp / "dict");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+8251]  ReadLattice: Word PoS not in dict"), std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, UnitMissingFromHmmList) {
  ErrDir d;
  std::string list = slurp(golden("htk/models.lst"));
  list.erase(list.find("PoS\n"), 4);
  spit(d.tmp / "models.lst", list);
  RunResult r = d.recognise("", d.tmp / "one.scp", "", d.tmp / "models.lst");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+8231]  GetHCIModel: Cannot find hmm [\?\?\?-]PoS[+\?\?\?]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, DataDimensionNotMatchingModels) {
  ErrDir d;
  spit(d.tmp / "d32.usr", parm_file(20, 32, 9, 0.1f));
  spit(d.tmp / "d32.scp", "d32.usr\n");
  RunResult r = d.recognise("", d.tmp / "d32.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+8571]  ProcessFile: data in d32.usr has 32 values per frame but "
                       "the models expect 33"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, SampleKindNotMatchingModels) {
  ErrDir d;
  spit(d.tmp / "mfcc.mfc", parm_file(20, 33, 6, 0.1f));
  spit(d.tmp / "mfcc.scp", "mfcc.mfc\n");
  spit(d.tmp / "config", "");
  RunResult r = d.recognise("", d.tmp / "mfcc.scp", "", "", d.tmp / "config");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3231]  ProcessFile: Incompatible sample kind MFCC vs USER"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, NoTokenSurvivedAsHtk) {
  ErrDir d;
  // HTK 3.4.1 with -t 5: the file is left out of the MLF, exit status 0.
  RunResult r = d.recognise("-T 1 -t 5", d.tmp / "one.scp");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("File: corpus/data/u2_test_001.usr\n"
                       "No tokens survived to final node of network\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(d.tmp / "out.mlf"), "#!MLF!#\n");
  EXPECT_NE(r.err.find("WARNING [-8570]  ProcessFile: no token survived"), std::string::npos);
}

TEST(HViteErrors, ForceOutputGivesPartialHypothesisAsHtk) {
  ErrDir d;
  spit(d.tmp / "config", "TARGETKIND = USER\nHREC: FORCEOUT = T\n");
  RunResult r = d.recognise("-T 1 -t 5", d.tmp / "one.scp", "", "", d.tmp / "config");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("No tokens survived to final node of network\n"
                       "  Output most likely partial hypothesis within network\n"
                       "SIL  ==  [308 frames] -263.9914 [Ac=-81309.4 LM=0.0] (Act=1.2)\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(d.tmp / "out.mlf"),
            "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n0 6200000 SIL 5004.839844\n.\n");
}

TEST(HViteErrors, TooShortUtteranceHasNoSurvivor) {
  ErrDir d;
  spit(d.tmp / "short.usr", parm_file(3, 33, 9, 0.1f));
  spit(d.tmp / "short.scp", "short.usr\n");
  RunResult r = d.recognise("-T 1", d.tmp / "short.scp");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("No tokens survived to final node of network\n"), std::string::npos);
  EXPECT_EQ(slurp(d.tmp / "out.mlf"), "#!MLF!#\n");
}

TEST(HViteErrors, AlignmentWordMissingFromDictionary) {
  ErrDir d;
  spit(d.tmp / "ref.mlf", "#!MLF!#\n\"*/u2_test_001.lab\"\nSIL\nXYZ\nSIL\n.\n");
  RunResult r = d.hvite("-a -I ref.mlf -i out.mlf -S one.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+8220]  LatticeFromLabels: Word XYZ not defined in dictionary"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, AlignmentWithoutTranscription) {
  ErrDir d;
  spit(d.tmp / "ref.mlf", "#!MLF!#\n\"*/other.lab\"\nSIL\n.\n");
  RunResult r = d.hvite("-a -I ref.mlf -i out.mlf -S one.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("u2_test_001.lab"), std::string::npos) << r.err;
  EXPECT_FALSE(d.has_output());
}

TEST(HViteErrors, BadOptionValues) {
  ErrDir d;
  RunResult r = d.recognise("-p 5000", d.tmp / "one.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+5022]"), std::string::npos) << r.err;
  r = d.run_with_data("-a -w");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Must choose either alignment from network or labels"), std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

// -n i [N]: i in 2..1024 and N in 1..10000 (HTK's ranges, error 5022);
// a non-integer N is HTK's 5021; N > 1 (N-best lists) is refused.
TEST(HViteErrors, BadTokenAndNBestCounts) {
  ErrDir d;
  const std::pair<const char*, const char*> cases[] = {
      {"-n 1", "ERROR [+5022]  GetChkedInt: 1 out of range in option -n [2..1024]"},
      {"-n 1025", "ERROR [+5022]  GetChkedInt: 1025 out of range in option -n [2..1024]"},
      {"-n x", "ERROR [+5021]"},
      {"-n 4 0", "ERROR [+5022]  GetChkedInt: 0 out of range in option -n [1..10000]"},
      {"-n 4 2.5", "ERROR [+5021]  GetChkedInt: Integer Arg Required for n option"},
  };
  for (const auto& [opts, msg] : cases) {
    RunResult r = d.recognise(opts, d.tmp / "one.scp");
    EXPECT_NE(r.status, 0) << opts;
    EXPECT_NE(r.err.find(msg), std::string::npos) << opts << ": " << r.err;
    EXPECT_FALSE(d.has_output()) << opts;
  }
}

// Options go before the files; HTK rejects one among the data files.
TEST(HViteErrors, OptionAmongDataFiles) {
  ErrDir d;
  RunResult r = d.run_with_data("-w " + d.h + "/grasp.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run(tool("HVite") + " -C " + d.h + "/config -H " + d.h + "/hmm10/hmmdefs -w " + d.h +
              "/grasp.slf " + d.h + "/dict " + d.h + "/models.lst corpus/data/u2_test_001.usr -l .",
          d.tmp.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3219]  DoRecognition: Data file name expected"), std::string::npos)
      << r.err;
  EXPECT_NE(run("test -e u2_test_001.rec", d.tmp.path()).status, 0);
}

TEST(HViteErrors, MissingNetworkFile) {
  ErrDir d;
  RunResult r = d.hvite("-i out.mlf -w nosuch.slf -S one.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3210]  DoRecognition: Cannot open Word Net file nosuch.slf"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}

// The HNET context settings on a monophone system, as HTK 3.4.1 runs them:
// ALLOWXWRDEXP and FORCECXTEXP define no contexts, so the network and the
// result are the context-free ones (HTK's rec.mlf); FORCECXTEXP with
// ALLOWCXTEXP off is HTK's error 8230 (exit 38).
TEST(HViteErrors, ContextSettingsOnMonophones) {
  ErrDir d;
  spit(d.tmp / "net.cfg", "HNET: ALLOWXWRDEXP = T\nFORCECXTEXP = T\n");
  RunResult ok = d.recognise("-C net.cfg", golden("htk/test.scp"));
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(slurp(d.tmp / "out.mlf"), slurp(golden("htk/rec.mlf")));
  spit(d.tmp / "net.cfg", "FORCECXTEXP = T\nALLOWCXTEXP = F\n");
  RunResult r = d.recognise("-C net.cfg", "one.scp");
  EXPECT_EQ(r.status, 38);
  EXPECT_NE(r.err.find("ERROR [+8230]  ExpandWordNet: No contexts defined and FORCECXTEXT is true"),
            std::string::npos)
      << r.err;
}

// An output that cannot be written stops HVite cleanly with any thread
// count: HTK's error and exit code, no crash while workers still run.
TEST(HViteErrors, UnwritableOutputWithThreadsIsACleanError) {
  ErrDir d;
  spit(d.tmp / "test.scp", slurp(golden("htk/test.scp")));
  for (const char* threads : {"1", "2"}) {
    RunResult r = d.recognise(std::string("-N ") + threads + " -n 4 5 -z lat -l nodir",
                              d.tmp / "test.scp");
    EXPECT_EQ(r.status, 3211 % 256) << threads << r.err;
    EXPECT_NE(r.err.find("ERROR [+3211]  OpenOutput: Cannot create output file "
                         "nodir/u1_test_001.lat"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(d.has_output());
  }
}

// !NULL nodes in a loop: HTK's SANITY check in MoveToRecent (HTK 3.4.1
// stops the same way); the decoder used to recurse until the stack
// overflowed.
TEST(HViteErrors, NullNodeLoopIsHtkError8521) {
  ErrDir d;
  spit(d.tmp / "cyc.slf",
       "VERSION=1.0\nN=5 L=6\nI=0 W=!NULL\nI=1 W=!NULL\nI=2 W=!NULL\nI=3 W=SIL\nI=4 W=!NULL\n"
       "J=0 S=0 E=1\nJ=1 S=1 E=2\nJ=2 S=2 E=1\nJ=3 S=2 E=3\nJ=4 S=3 E=4\nJ=5 S=1 E=3\n");
  RunResult r = d.hvite("-i out.mlf -S " + d.tmp / "one.scp" + " -w " + d.tmp / "cyc.slf");
  EXPECT_EQ(r.status, 8521 % 256) << r.err;
  EXPECT_NE(r.err.find("ERROR [+8521]  MoveToRecent: Loop resulted in circular move"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(d.has_output());
}
