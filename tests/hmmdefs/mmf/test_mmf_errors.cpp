// Malformed or inconsistent HMM definitions: each is an HtkError with
// HTK's number and a message naming the file, position and culprit.
#include <gtest/gtest.h>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

const char* kOpts = "~o <VECSIZE> 2 <USER> <DIAGC>\n";

const char* kModel =
    "~h \"m\"\n<BEGINHMM> <NUMSTATES> 3\n<STATE> 2\n<MEAN> 2 0 0\n<VARIANCE> 2 1 1\n"
    "<TRANSP> 3\n0 1 0\n0 0.5 0.5\n0 0 0\n<ENDHMM>\n";

struct Case {
  ghtk::test::TempDir dir;
  // Writes the MMF and loads it with list "m"; returns the error.
  HtkError load(const std::string& mmf, const std::string& list = "m\n") {
    ghtk::test::spit(dir / "mmf", mmf);
    ghtk::test::spit(dir / "list", list);
    return expect_htk_error([&] { load_hmm_set({dir / "mmf"}, dir / "list", MmfConfig{}); });
  }
  // The inner (first) frame: what went wrong, before callers' context.
  static const ErrorFrame& inner(const HtkError& e) { return e.frames().front(); }
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(MmfErrors, GoodFileLoads) {
  Case c;
  ghtk::test::spit(c.dir / "mmf", std::string(kOpts) + kModel);
  ghtk::test::spit(c.dir / "list", "m\n");
  HmmSet hs = load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{});
  EXPECT_EQ(hs.num_physical(), 1);
}

TEST(MmfErrors, UnknownKeywordNamesFileLineAndToken) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<MEAN>", "<MEEN>"));
  EXPECT_EQ(Case::inner(e).code, 7050);
  EXPECT_NE(Case::inner(e).text.find("Unknown symbol MEEN"), std::string::npos) << e.what();
  EXPECT_NE(Case::inner(e).text.find("line 5/col 7"), std::string::npos) << e.what();
  EXPECT_NE(Case::inner(e).text.find(c.dir / "mmf"), std::string::npos) << e.what();
}

TEST(MmfErrors, KeywordsAreCaseInsensitive) {
  Case c;
  std::string lower = replace(replace(std::string(kModel), "<BEGINHMM>", "<BeginHmm>"), "<MEAN>", "<mean>");
  ghtk::test::spit(c.dir / "mmf", std::string(kOpts) + lower);
  ghtk::test::spit(c.dir / "list", "m\n");
  EXPECT_EQ(load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{}).num_physical(), 1);
}

TEST(MmfErrors, TooFewNumbers) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<MEAN> 2 0 0", "<MEAN> 2 0"));
  EXPECT_EQ(Case::inner(e).code, 7050);
  EXPECT_NE(Case::inner(e).text.find("Mean Vector expected"), std::string::npos) << e.what();
}

TEST(MmfErrors, GarbageInsteadOfSymbol) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + "hello");
  EXPECT_EQ(Case::inner(e).code, 7050);
  EXPECT_NE(Case::inner(e).text.find("Symbol expected"), std::string::npos) << e.what();
}

TEST(MmfErrors, IllegalMacroType) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + "~q \"x\"")).code, 7050);
}

TEST(MmfErrors, MissingMacro) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<VARIANCE> 2 1 1", "~v \"nowhere\""));
  EXPECT_EQ(Case::inner(e).code, 7035);
  EXPECT_NE(Case::inner(e).text.find("no macro nowhere, type v"), std::string::npos) << e.what();
}

TEST(MmfErrors, DuplicateMacro) {
  Case c;
  std::string v = "~v \"f\" <VARIANCE> 2 1 1\n";
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + v + v + kModel)).code, 7036);
}

TEST(MmfErrors, OptionsMustComeBeforeSharedMacros) {
  // HCompV's vFloors file alone: HTK's 7032 "options not set".
  Case c;
  HtkError e = c.load(std::string("~v \"varFloor1\" <VARIANCE> 2 1 1\n") + kModel);
  EXPECT_EQ(Case::inner(e).code, 7032);
  EXPECT_NE(Case::inner(e).text.find("CheckOptions: options not set in HMM Set"), std::string::npos);
}

TEST(MmfErrors, ModelWithoutVectorSize) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(kModel)).code, 7032);
}

TEST(MmfErrors, MeanSizeAgainstVecSize) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<MEAN> 2 0 0", "<MEAN> 3 0 0 0"));
  EXPECT_EQ(Case::inner(e).code, 7030);
  EXPECT_NE(Case::inner(e).text.find("mean of m: state 2, stream 1, mixture 1 has size 3"), std::string::npos)
      << e.what();
  EXPECT_EQ(e.code(), 7031);  // outer frame: LoadHMMSet: Invalid HMM data
}

TEST(MmfErrors, VarianceSize) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + replace(kModel, "<VARIANCE> 2 1 1", "<VARIANCE> 1 1"))).code,
            7030);
}

TEST(MmfErrors, ZeroAndNegativeVariance) {
  for (const char* bad : {"<VARIANCE> 2 1 0", "<VARIANCE> 2 -1 1"}) {
    Case c;
    HtkError e = c.load(std::string(kOpts) + replace(kModel, "<VARIANCE> 2 1 1", bad));
    EXPECT_EQ(Case::inner(e).code, 7030) << bad;
    EXPECT_NE(Case::inner(e).text.find("is not positive"), std::string::npos) << e.what();
  }
}

TEST(MmfErrors, NotANumber) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + replace(kModel, "<MEAN> 2 0 0", "<MEAN> 2 0 nan"))).code, 7030);
  Case d;
  EXPECT_EQ(Case::inner(d.load(std::string(kOpts) + replace(kModel, "<VARIANCE> 2 1 1", "<VARIANCE> 2 1 inf"))).code,
            7030);
  Case e;
  EXPECT_EQ(Case::inner(e.load(std::string(kOpts) + replace(kModel, "0 0.5 0.5", "0 nan 0.5"))).code, 7031);
}

TEST(MmfErrors, CovarianceKindAgainstGlobalKind) {
  Case c;
  std::string opts = "~o <VECSIZE> 2 <USER> <FULLC>\n";
  HtkError e = c.load(opts + kModel);
  EXPECT_EQ(Case::inner(e).code, 7032);
  EXPECT_NE(Case::inner(e).text.find("change global cov type to DiagC"), std::string::npos);
}

TEST(MmfErrors, TransitionRowSum) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "0 0.5 0.5", "0 0.5 0.6"));
  EXPECT_EQ(Case::inner(e).code, 7031);
  EXPECT_NE(Case::inner(e).text.find("Bad Trans Mat Sum in Row 2"), std::string::npos) << e.what();
}

TEST(MmfErrors, StreamWidthsAgainstVecSize) {
  Case c;
  HtkError e = c.load(std::string("~o <VECSIZE> 3 <STREAMINFO> 2 1 1 <USER>\n") + kModel);
  EXPECT_EQ(Case::inner(e).code, 7030);
  EXPECT_NE(Case::inner(e).text.find("stream widths add up to 2"), std::string::npos) << e.what();
}

TEST(MmfErrors, HugeSizesAreRejectedNotAllocated) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + replace(kModel, "<TRANSP> 3", "<TRANSP> 30000"))).code, 7050);
  Case d;
  std::string full = "~o <VECSIZE> 2 <USER> <FULLC>\n~i \"x\" <INVCOVAR> 30000 1 2 3\n";
  EXPECT_EQ(Case::inner(d.load(full + kModel)).code, 7050);
}

TEST(MmfErrors, MutatedFilesNeverCrash) {
  // Every corruption of a small tied MMF is either loaded or rejected with
  // an HtkError; none may crash or hang.
  std::string good = ghtk::test::slurp(ghtk::test::source("tests/golden/mmf/tied.mmf"));
  std::string bin;
  {
    Case c;
    ghtk::test::spit(c.dir / "t", good);
    HmmSet hs = load_hmm_set({c.dir / "t"}, "", MmfConfig{});
    bin = format_mmf(hs, 1, true, MmfConfig{});
  }
  uint32_t seed = 12345;
  auto rnd = [&](uint32_t n) { seed = seed * 1103515245u + 12345u; return (seed >> 8) % n; };
  const char junk[] = " <>~:.#\"0123456789-e\n\x00\x15\x04\xff";
  int loaded = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    std::string s = i % 2 ? good : bin;
    for (int k = 0, n = 1 + rnd(3); k < n; ++k) {
      size_t p = rnd(static_cast<uint32_t>(s.size()));
      switch (rnd(3)) {
        case 0: s[p] = junk[rnd(sizeof junk - 1)]; break;
        case 1: s.erase(p, 1 + rnd(8)); break;
        default: s.insert(p, 1, junk[rnd(sizeof junk - 1)]); break;
      }
    }
    Case c;
    ghtk::test::spit(c.dir / "mmf", s);
    try {
      load_hmm_set({c.dir / "mmf"}, "", MmfConfig{});
      ++loaded;
    } catch (const HtkError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 100);
  EXPECT_EQ(loaded + rejected, 300);
}

TEST(MmfErrors, TransitionMatrixSize) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<TRANSP> 3\n0 1 0\n0 0.5 0.5\n0 0 0",
                                                   "<TRANSP> 4\n0 1 0 0\n0 0.5 0.5 0\n0 0 0.5 0.5\n0 0 0 0"));
  EXPECT_EQ(Case::inner(e).code, 7030);
}

TEST(MmfErrors, MixtureWeightsSum) {
  Case c;
  std::string two = "<NUMMIXES> 2\n<MIXTURE> 1 0.5 <MEAN> 2 0 0 <VARIANCE> 2 1 1\n"
                    "<MIXTURE> 2 0.2 <MEAN> 2 0 0 <VARIANCE> 2 1 1\n";
  HtkError e = c.load(std::string(kOpts) + replace(kModel, "<MEAN> 2 0 0\n<VARIANCE> 2 1 1\n", two));
  EXPECT_EQ(Case::inner(e).code, 7031);
  EXPECT_NE(Case::inner(e).text.find("Mix weights sum"), std::string::npos);
}

TEST(MmfErrors, StateMissingOrOutOfRange) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + replace(kModel, "<STATE> 2", "<STATE> 3"))).code, 7050);
  Case d;
  std::string four = replace(replace(kModel, "<NUMSTATES> 3", "<NUMSTATES> 4"),
                             "<TRANSP> 3\n0 1 0\n0 0.5 0.5\n0 0 0",
                             "<TRANSP> 4\n0 1 0 0\n0 0.5 0.5 0\n0 0 0.5 0.5\n0 0 0 0");
  HtkError e = d.load(std::string(kOpts) + four);
  EXPECT_EQ(Case::inner(e).code, 7030);
  EXPECT_NE(Case::inner(e).text.find("state 3 has NULL info"), std::string::npos);
}

TEST(MmfErrors, ModelNotDefinedAnywhere) {
  // A list name with no definition in the MMFs and no file of its own.
  Case c;
  HtkError e = c.load(std::string(kOpts) + kModel, "m\nghost\n");
  // HTK's two frames: the source that cannot be opened, then the loader's.
  EXPECT_EQ(Case::inner(e).code, 5010);
  EXPECT_NE(Case::inner(e).text.find("InitSource: Cannot open source file"), std::string::npos);
  EXPECT_EQ(e.frames().at(1).code, 7010);
  EXPECT_NE(e.frames().at(1).text.find("LoadHMMSet: Can't find file"), std::string::npos);
  EXPECT_NE(e.frames().at(1).text.find("ghost"), std::string::npos);
}

TEST(MmfErrors, OtherModelsRejectedWhenNotAllowed) {
  Case c;
  ghtk::test::spit(c.dir / "mmf", std::string(kOpts) + kModel + replace(kModel, "\"m\"", "\"other\""));
  ghtk::test::spit(c.dir / "list", "m\n");
  EXPECT_EQ(load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{}).num_physical(), 1);
  MmfConfig strict;
  strict.allow_others = false;
  HtkError e = expect_htk_error([&] { load_hmm_set({c.dir / "mmf"}, c.dir / "list", strict); });
  EXPECT_EQ(e.code(), 7030);
}

TEST(MmfErrors, RepeatedLogicalNameInList) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + kModel, "m\nm\n");
  EXPECT_EQ(Case::inner(e).code, 7036);
  EXPECT_EQ(e.code(), 7060);
}

TEST(MmfErrors, ListLineWithThreeNames) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + kModel, "m a b\n")).code, 7060);
}

TEST(MmfErrors, MissingFiles) {
  EXPECT_EQ(expect_htk_error([] { load_hmm_set({"/nonexistent/mmf"}, "", MmfConfig{}); }).code(), 7010);
  EXPECT_EQ(expect_htk_error([] { load_hmm_set({}, "/nonexistent/list", MmfConfig{}); }).code(), 7010);
}

TEST(MmfErrors, UnsupportedFeaturesAreNamed) {
  Case c;
  EXPECT_EQ(Case::inner(c.load(std::string(kOpts) + "~x \"t\" <XFORM> 2 2 1 0 0 1\n" + kModel)).code, 7037);
  Case d;  // <TMix> is read (test_mmf_tiedmix.cpp); its pool must exist
  HtkError e = d.load(std::string(kOpts) + replace(kModel, "<MEAN> 2 0 0\n<VARIANCE> 2 1 1", "<TMIX> \"cb\" 1.0"));
  EXPECT_EQ(Case::inner(e).code, 7035) << e.what();
  EXPECT_NE(Case::inner(e).text.find("GetTiedMixtures: Unknown tied mix macro name cb1"), std::string::npos) << e.what();
}

TEST(MmfErrors, TruncatedBinaryFile) {
  Case c;
  ghtk::test::spit(c.dir / "good", std::string(kOpts) + kModel);
  ghtk::test::spit(c.dir / "list", "m\n");
  HmmSet hs = load_hmm_set({c.dir / "good"}, c.dir / "list", MmfConfig{});
  std::string bin = format_mmf(hs, 1, true, MmfConfig{});
  for (size_t cut : {bin.size() - 3, bin.size() / 2, size_t(20)}) {
    ghtk::test::spit(c.dir / "mmf", bin.substr(0, cut));
    HtkError e = expect_htk_error([&] { load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{}); });
    EXPECT_EQ(Case::inner(e).code, 7050) << cut << ": " << e.what();
  }
}

TEST(MmfErrors, SaveToMissingDirectoryLeavesNothing) {
  Case c;
  ghtk::test::spit(c.dir / "mmf", std::string(kOpts) + kModel);
  ghtk::test::spit(c.dir / "list", "m\n");
  HmmSet hs = load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{});
  HtkError e = expect_htk_error([&] { save_hmm_set(hs, c.dir / "no/such/dir", "", "", false, MmfConfig{}); });
  EXPECT_EQ(e.code(), 7011);
}

}  // namespace

// A variance floor macro that no Gaussian uses is checked too: negative or
// not a number is a damaged file (HTK reads it on trust); zero is a valid
// floor.
TEST(MmfErrors, NegativeVarianceFloorMacro) {
  Case c;
  HtkError e = c.load(std::string(kOpts) + "~v \"varFloor1\"\n<VARIANCE> 2 0.1 -0.2\n" + kModel);
  EXPECT_EQ(Case::inner(e).code, 7030);
  EXPECT_NE(Case::inner(e).text.find("variance 2 of macro ~v \"varFloor1\" is negative"),
            std::string::npos)
      << Case::inner(e).text;
  ghtk::test::spit(c.dir / "mmf", std::string(kOpts) + "~v \"varFloor1\"\n<VARIANCE> 2 0 0.1\n" + kModel);
  EXPECT_NO_THROW(load_hmm_set({c.dir / "mmf"}, c.dir / "list", MmfConfig{}));
}
