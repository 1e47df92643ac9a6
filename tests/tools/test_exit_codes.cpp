// HTK's chained errors on the commonest failures, so scripts see HTK's exit
// status (the outermost code modulo 256): a missing -H file, a missing HMM
// list, a network word missing from the dictionary. The codes and outer
// frames were read from HTK 3.4.1 on the same failures.
#include <gtest/gtest.h>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

struct Failure {
  const char* what;
  std::string command;
  int code;            // HTK's outermost code
  const char* frames;  // the inner and outer frames, as printed
};

std::vector<Failure> failures() {
  const std::string h = golden("htk");
  const std::string vite = "HVite -C " + h + "/config -S " + h + "/test.scp -w " + h + "/grasp.slf ";
  return {
      {"HVite -H missing", vite + "-H nosuch " + h + "/dict " + h + "/models.lst", 3228,
       "  ERROR [+7010]  LoadAllMacros: Cannot open file nosuch\n"
       "  ERROR [+3228]  Initialise: LoadHMMSet failed\n"},
      {"HVite list missing", vite + "-H " + h + "/hmm10/hmmdefs " + h + "/dict nosuch.lst", 3228,
       "  ERROR [+7010]  InitHMMSet: Can't open list file nosuch.lst\n"
       "  ERROR [+3228]  Initialise: MakeHMMSet failed\n"},
      {"HVite word not in dict", vite + "-H " + h + "/hmm10/hmmdefs one_word.dict " + h + "/models.lst",
       3210,
       "  ERROR [+8251]  ReadLattice: Word GARB not in dict\n"
       "  ERROR [+3210]  DoAlignment: ReadLattice failed\n"},
      {"HERest -H missing",
       "HERest -C " + h + "/config -H nosuch -S " + h + "/train.scp -M . " + h + "/models.lst", 2321,
       "  ERROR [+7010]  LoadAllMacros: Cannot open file nosuch\n"
       "  ERROR [+2321]  Initialise: LoadHMMSet failed\n"},
      {"HHEd -H missing", "HHEd -H nosuch -M . /dev/null " + h + "/models.lst", 2628,
       "  ERROR [+7010]  LoadAllMacros: Cannot open file nosuch\n"
       "  ERROR [+2628]  Initialise: LoadHMMSet failed\n"},
  };
}

}  // namespace

TEST(ExitCodes, ChainedAsHtk) {
  TempDir d;
  spit(d / "one_word.dict", "SIL sil\n");
  for (const Failure& f : failures()) {
    RunResult r = run(f.command, d.path());
    EXPECT_EQ(r.status, f.code % 256) << f.what << "\n" << r.err;
    EXPECT_NE(r.err.find(f.frames), std::string::npos) << f.what << "\n" << r.err;
  }
}
