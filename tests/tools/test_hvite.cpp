// HVite against HTK 3.4.1: the golden recognition and alignment outputs
// (byte for byte), the -T 1 log, and options checked against lines HTK
// printed for the same input (quoted below).
#include <gtest/gtest.h>

#include <string>

#include "htkio/base/files.h"
#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

// A run directory where "corpus/..." resolves as in the golden recipe.
struct GraspDir {
  TempDir tmp;
  GraspDir() {
    run("ln -s " + golden("corpus") + " corpus", tmp.path());
    spit(tmp / "one.scp", "corpus/data/u2_test_001.usr\n");
  }
  // HVite with the golden models, dictionary and HMM list.
  RunResult hvite(const std::string& opts, const std::string& tail) const {
    std::string h = golden("htk");
    return run(tool("HVite") + " -C " + h + "/config -H " + h + "/hmm10/hmmdefs " + opts + " " + h +
                   "/dict " + h + "/models.lst " + tail,
               tmp.path());
  }
  RunResult recognise(const std::string& opts, const std::string& scp = "") const {
    std::string s = scp.empty() ? golden("htk/test.scp") : scp;
    return hvite(opts + " -S " + s + " -w " + golden("htk/grasp.slf"), "");
  }
  std::string out(const std::string& rel) const { return slurp(tmp / rel); }
  // hmmdefs and models.lst here: the golden models plus the tee model sp.
  void add_sp_models() const {
    spit(tmp / "hmmdefs", golden_models_with_sp());
    spit(tmp / "models.lst", slurp(golden("htk/models.lst")) + "sp\n");
  }
};

// The text's first prefix.size() characters, to compare a file's head.
std::string head(const std::string& text, const std::string& prefix) {
  return text.substr(0, prefix.size());
}
#define EXPECT_HEAD(text, prefix) EXPECT_EQ(head(text, prefix), prefix)

std::string without_first_line(const std::string& s) { return s.substr(s.find('\n') + 1); }

}  // namespace

TEST(HVite, RecognitionGivesGoldenMlfAndLog) {
  GraspDir d;
  RunResult r = d.recognise("-T 1 -i rec.mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("rec.mlf"), slurp(golden("htk/rec.mlf")));
  EXPECT_EQ(r.out, without_first_line(slurp(golden("htk/logs/HVite_rec.log"))));
}

TEST(HVite, ForcedAlignmentGivesGoldenMlfAndLog) {
  GraspDir d;
  RunResult r = d.hvite("-T 1 -a -f -I " + golden("corpus/ref.mlf") + " -i align.mlf -S " +
                            golden("htk/align.scp"),
                        "");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("align.mlf"), slurp(golden("htk/align.mlf")));
  EXPECT_EQ(r.out, without_first_line(slurp(golden("htk/logs/HVite_align.log"))));
}

TEST(HVite, StateAndModelLevelAsHtk) {
  GraspDir d;
  ASSERT_EQ(d.recognise("-f -m -i o.mlf", d.tmp / "one.scp").status, 0);
  // HTK 3.4.1: HVite -f -m ... on u2_test_001.
  EXPECT_HEAD(d.out("o.mlf"),
              "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n"
            "0 100000 s2 51.872726 SIL 5217.444824 SIL\n"
            "100000 5900000 s3 4713.933105\n"
            "5900000 6500000 s4 451.639008\n"
            "6500000 7300000 s2 521.567566 TVI 842.773438 TVI\n");
}

TEST(HVite, ModelLevelAndNormalisedScoresAsHtk) {
  GraspDir d;
  ASSERT_EQ(d.recognise("-m -i o.mlf", d.tmp / "one.scp").status, 0);
  EXPECT_EQ(d.out("o.mlf"),
            "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n"
            "0 6500000 SIL 5217.444824 SIL\n6500000 9700000 TVI 842.773438 TVI\n"
            "9700000 22000000 REL 3588.162598 REL\n22000000 30800000 SIL 7135.871094 SIL\n.\n");
  ASSERT_EQ(d.recognise("-o N -i n.mlf", d.tmp / "one.scp").status, 0);
  EXPECT_EQ(d.out("n.mlf"),
            "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n"
            "0 6500000 SIL 80.268379\n6500000 9700000 TVI 26.336670\n"
            "9700000 22000000 REL 29.172054\n22000000 30800000 SIL 81.089447\n.\n");
}

TEST(HVite, OutputOptionLettersAsHtk) {
  GraspDir d;
  ASSERT_EQ(d.recognise("-o C -i c.mlf", d.tmp / "one.scp").status, 0);
  EXPECT_EQ(d.out("c.mlf"),
            "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n"
            "50000 6450000 SIL 5217.444824\n6550000 9650000 TVI 842.773438\n"
            "9750000 21950000 REL 3588.162598\n22050000 30750000 SIL 7135.871094\n.\n");
  ASSERT_EQ(d.recognise("-o TS -i t.mlf", d.tmp / "one.scp").status, 0);
  EXPECT_EQ(d.out("t.mlf"), "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\nSIL\nTVI\nREL\nSIL\n.\n");
  ASSERT_EQ(d.recognise("-f -o W -i w.mlf", d.tmp / "one.scp").status, 0);
  EXPECT_HEAD(d.out("w.mlf"),
              "#!MLF!#\n\"corpus/data/u2_test_001.rec\"\n"
            "0 100000 SIL[2] 51.872726\n100000 5900000 SIL[3] 4713.933105\n");
}

TEST(HVite, PenaltyAndGrammarScaleAsHtk) {
  GraspDir d;
  RunResult r = d.recognise("-T 1 -p -20 -s 2 -i p.mlf", d.tmp / "one.scp");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("SIL TVI REL SIL  ==  [308 frames] 54.1697 [Ac=16784.3 LM=-100.0] "
                       "(Act=41.8)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(d.out("p.mlf").find("0 6500000 SIL 5197.444824\n"), std::string::npos);
}

TEST(HVite, PruningAsHtk) {
  GraspDir d;
  // HTK 3.4.1 with -t 100 -u 10 -v 40: only two files survive.
  RunResult r = d.recognise("-T 1 -t 100 -u 10 -v 40 -i p.mlf");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("SIL TVI REL SIL  ==  [308 frames] 54.0668 [Ac=16652.6 LM=0.0] (Act=10.8)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("SIL PoE GARB REL SIL PE REL SIL  ==  [741 frames] -259.9057 "
                       "[Ac=-192590.1 LM=0.0] (Act=5.4)"),
            std::string::npos);
  // -u counts word-end instances too and prunes before each frame.
  r = d.recognise("-T 1 -u 5 -i u.mlf", d.tmp / "one.scp");
  EXPECT_NE(r.out.find("SIL GARB TVI REL SIL  ==  [308 frames] 54.4621 [Ac=16774.3 LM=0.0] "
                       "(Act=28.3)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(d.out("u.mlf").find("6500000 6700000 GARB 117.940575\n"), std::string::npos);
}

TEST(HVite, BoundaryWordInAlignmentAsHtk) {
  GraspDir d;
  RunResult r = d.hvite("-T 1 -a -b SIL -f -I " + golden("corpus/ref.mlf") + " -i b.mlf -S " +
                            (d.tmp / "one.scp"),
                        "");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Created lattice with 6 nodes / 5 arcs from label file\n"
                       "SIL SIL TVI REL SIL SIL  ==  [308 frames] 54.3162 [Ac=16729.4 LM=0.0] "
                       "(Act=12.4)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(d.out("b.mlf").find("100000 1200000 SIL[3] 888.686523\n"), std::string::npos);
}

TEST(HVite, LabelFilesInDirectoryWithExtension) {
  GraspDir d;
  run("mkdir out", d.tmp.path());
  RunResult r = d.recognise("-l out -y txt", d.tmp / "one.scp");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("out/u2_test_001.txt"),
            "0 6500000 SIL 5217.444824\n6500000 9700000 TVI 842.773438\n"
            "9700000 22000000 REL 3588.162598\n22000000 30800000 SIL 7135.871094\n");
}

TEST(HVite, ThreadsGiveIdenticalOutputInOrder) {
  GraspDir d;
  RunResult one = d.recognise("-T 1 -f -i one.mlf");
  RunResult two = d.recognise("-T 1 -f -N 2 -i two.mlf");
  RunResult four = d.recognise("-T 1 -f -N 4 -i four.mlf");
  ASSERT_EQ(one.status, 0);
  ASSERT_EQ(two.status, 0);
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out, four.out);
  EXPECT_EQ(d.out("one.mlf"), d.out("two.mlf"));
  EXPECT_EQ(d.out("one.mlf"), d.out("four.mlf"));
}

// The thread count from the config (NUMTHREADS, global or HVITE:), with
// HTK's range error; HTK's -j (incremental adaptation) is refused, never
// read as a thread count.
TEST(HVite, ThreadCountFromConfigAndHtkJRefused) {
  GraspDir d;
  spit(d.tmp / "threads.cfg", "HVITE: NUMTHREADS = 3\n");
  spit(d.tmp / "zero.cfg", "NUMTHREADS = 0\n");
  RunResult one = d.recognise("-i one.mlf");
  RunResult three = d.recognise("-C threads.cfg -i three.mlf");
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_EQ(d.out("one.mlf"), d.out("three.mlf"));
  RunResult zero = d.recognise("-C zero.cfg -i zero.mlf");
  EXPECT_EQ(zero.status, 5022 % 256);
  EXPECT_NE(zero.err.find("NUMTHREADS = 0 out of range [1..256]"), std::string::npos) << zero.err;
  RunResult j = d.recognise("-j 2 -i j.mlf");
  EXPECT_EQ(j.status, 3230 % 256);
  EXPECT_NE(j.err.find("incremental adaptation (-j) is not supported"), std::string::npos) << j.err;
  EXPECT_FALSE(ghtk::file_exists(d.tmp / "j.mlf"));
}

TEST(HVite, TeeModelsPronunciationProbsAndOutputSymbolsAsHtk) {
  GraspDir d;
  // An "sp" tee model (1 emitting state, copied from SIL's third state,
  // entry->exit 0.3) after some words; GARB with two weighted
  // pronunciations; REL printed as RELEASE, SIL printed as nothing.
  d.add_sp_models();
  spit(d.tmp / "dict",
       "Add Add sp\nCMF CMF\nGARB 0.7 GARB\nGARB 0.3 GARB sp\nLat Lat\nPE PE\nPMF PMF sp\n"
       "PoD PoD\nPoE PoE\nPoH PoH\nPoI PoI\nPoS PoS\nREL [RELEASE] REL sp\nSIL [] SIL\n"
       "TVI TVI\nTVII TVII\nTip Tip\nTpd Tpd\n");
  std::string h = golden("htk");
  RunResult r = run(tool("HVite") + " -T 1 -C " + h + "/config -H hmmdefs -i m.mlf -m -r 0.5 -p -5 -w " +
                        h + "/grasp.slf dict models.lst corpus/data/u1_test_001.usr",
                    d.tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // HTK 3.4.1 on the same files.
  EXPECT_EQ(r.out,
            "Read 18 physical / 18 logical HMMs\nRead lattice with 23 nodes / 66 arcs\n"
            "Created network with 57 nodes / 117 links\nFile: corpus/data/u1_test_001.usr\n"
            "SIL Tip GARB REL GARB SIL Tip REL GARB SIL  ==  [674 frames] 17.3716 "
            "[Ac=11763.4 LM=-55.0] (Act=54.2)\n");
  EXPECT_HEAD(d.out("m.mlf"),
              "#!MLF!#\n\"corpus/data/u1_test_001.rec\"\n"
              "0 6700000 SIL 4693.169922 SIL -5.000000\n"
              "6700000 8900000 Tip 313.898376 Tip -5.000000\n"
              "8900000 10400000 GARB 675.344299 GARB -5.000000\n"
              "10400000 25999999 REL 1065.161621 REL -5.000000\n"
              "25999999 25999999 sp -1.203973\n");
  r = run(tool("HVite") + " -C " + h + "/config -H hmmdefs -i w.mlf -r 0.5 -p -5 -w " + h +
              "/grasp.slf dict models.lst corpus/data/u1_test_001.usr",
          d.tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_HEAD(d.out("w.mlf"),
              "#!MLF!#\n\"corpus/data/u1_test_001.rec\"\n"
              "6700000 8900000 Tip 308.898376\n");
}

// HTK 3.4.1 writes the same MLF with -n 4 as without it (checked with
// /work/htk-build/bin/HVite on the golden data) and warns that no N-best
// list is asked for; -n 4 1 is the same.
TEST(HVite, TokensPerStateKeepTheOneBestAsHtk) {
  GraspDir d;
  RunResult r = d.recognise("-n 4 -i rec.mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("rec.mlf"), slurp(golden("htk/rec.mlf")));
  // Like HTK, the warning goes to stdout.
  EXPECT_NE(r.out.find("WARNING [-3230]  HVite: Performing nbest recognition with no nbest output"),
            std::string::npos)
      << r.out;
  RunResult one = d.recognise("-n 4 1 -i one.mlf");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(d.out("one.mlf"), slurp(golden("htk/rec.mlf")));
}

// HTK scripts often pass -J for adaptation; without -k HTK applies no
// transform, so the output is the plain recognition.
TEST(HVite, InputTransformDirIsAcceptedAndUnused) {
  GraspDir d;
  RunResult r = d.recognise("-J xforms mllr -i rec.mlf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("rec.mlf"), slurp(golden("htk/rec.mlf")));
}

// -F names the data format and -P the label output format, as in HTK
// (HTK 3.4.1 writes these ESPS label files for the golden test set).
TEST(HVite, DataAndLabelFormatOptions) {
  GraspDir d;
  RunResult r = d.recognise("-F HTK -P ESPS -l .", d.tmp / "one.scp");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(d.out("u2_test_001.rec"),
            "#\n0.650000 121 SIL\n0.970000 121 TVI\n2.200000 121 REL\n3.080000 121 SIL\n");
  // A parameter file read as WAV is not a RIFF file.
  r = d.recognise("-F WAV -i w.mlf", d.tmp / "one.scp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+6251]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not in RIFF format"), std::string::npos) << r.err;
}

// A dictionary repeating two pronunciations: HTK drops the duplicates
// (counted per network node: PoS once, SIL at both ends) and warns; with
// HNET: REMDUPPRON = F it keeps them. Lines as HTK 3.4.1 printed them.
TEST(HVite, DuplicatePronunciationsAsHtk) {
  GraspDir d;
  spit(d.tmp / "dict", slurp(golden("htk/dict")) + "PoS PoS\nSIL SIL\n");
  spit(d.tmp / "keep.cfg", "HNET: REMDUPPRON = F\n");
  const std::string h = golden("htk");
  auto hvite = [&](const std::string& opts) {
    return run(tool("HVite") + " -T 1 -C " + h + "/config " + opts + " -H " + h +
                   "/hmm10/hmmdefs -i rec.mlf -w " + h + "/grasp.slf dict " + h +
                   "/models.lst corpus/data/u2_test_001.usr",
               d.tmp.path());
  };
  RunResult r = hvite("");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Read lattice with 23 nodes / 66 arcs\n"
                       " WARNING [-8221]  InitPronHolders: Total of 3 duplicate pronunciations "
                       "removed in HVite\n"
                       "Created network with 45 nodes / 88 links\n"),
            std::string::npos)
      << r.out;
  r = hvite("-C keep.cfg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Created network with 51 nodes / 131 links\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("WARNING"), std::string::npos) << r.out;
}

// A pronunciation made of tee models only can be crossed in no time; HTK
// warns about each instance (HTK 3.4.1's lines for the same files).
TEST(HVite, TeeWordWarningAsHtk) {
  GraspDir d;
  d.add_sp_models();
  spit(d.tmp / "dict", slurp(source("tests/golden/nbest/input/dict_sp")) + "REL sp\n");
  const std::string h = golden("htk");
  RunResult r = run(tool("HVite") + " -T 1 -C " + h + "/config -H hmmdefs -i rec.mlf -w " + h +
                        "/grasp.slf dict models.lst corpus/data/u2_test_001.usr",
                    d.tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Read lattice with 23 nodes / 66 arcs\n"
                       " WARNING [-8232]  ExpandWordNet: Pronunciation 3 of REL is 'tee' word in "
                       "HVite\nCreated network with 71 nodes / 190 links\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("SIL TVI REL SIL  ==  [308 frames] 54.5036 [Ac=16787.1 LM=0.0] (Act=67.2)"),
            std::string::npos)
      << r.out;
}

// HNET: ADDSILPHONES = "sp SIL": a trailing SIL is stripped and each
// pronunciation made twice, ending in sp and in SIL (HTK 3.4.1's lines).
TEST(HVite, AddedSilenceUnitsAsHtk) {
  GraspDir d;
  d.add_sp_models();
  spit(d.tmp / "dict", slurp(source("tests/golden/nbest/input/dict_sp")));
  spit(d.tmp / "sil.cfg", "HNET: ADDSILPHONES = \"sp SIL\"\n");
  const std::string h = golden("htk");
  RunResult r = run(tool("HVite") + " -T 1 -C " + h + "/config -C sil.cfg -H hmmdefs -i rec.mlf -w " +
                        h + "/grasp.slf dict models.lst corpus/data/u2_test_001.usr",
                    d.tmp.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" WARNING [-8221]  InitPronHolders: Total of 4 duplicate pronunciations "
                       "removed in HVite\n"
                       " WARNING [-8232]  ExpandWordNet: Pronunciation 2 of SIL is 'tee' word in "
                       "HVite\n"
                       " WARNING [-8232]  ExpandWordNet: Pronunciation 2 of SIL is 'tee' word in "
                       "HVite\n"
                       "Created network with 153 nodes / 500 links\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("SIL TVI REL SIL  ==  [308 frames] 54.4962 [Ac=16784.8 LM=0.0] (Act=147.3)"),
            std::string::npos)
      << r.out;
}
