// HResults against HTK 3.4.1: the golden outputs (formats/hresults and
// htk/results*.txt) and outputs HTK wrote for the small inputs below,
// character for character except the date, and the tool's error paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "htkio/base/strings.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::run;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;
using ghtk::test::tool;

namespace {

// The run-dependent date, in both header styles.
std::string mask_date(const std::string& s) {
  static const std::regex date("(Date: |Analysis at )[A-Z][a-z]{2} [A-Z][a-z]{2} [ 0-9]{2} "
                               "[0-9:]{8} [0-9]{4}");
  return std::regex_replace(s, date, "$1DATE");
}

// Runs our HResults as "HResults args" (so -A echoes the same command
// line as HTK's logs) in cwd; returns stdout.
test::RunResult hresults(const std::string& args, const std::string& cwd) {
  return run(tool("HResults") + " " + args, cwd);
}

void expect_like_htk(const std::string& args, const std::string& cwd, const std::string& htk) {
  auto r = hresults(args, cwd);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(mask_date(r.out), mask_date(htk)) << "HResults " << args;
}

const char* kRef =
    "#!MLF!#\n\"*/s1_a.lab\"\n0 100 a\n100 200 B\n200 300 x-C+d\n.\n\"*/s2_b.lab\"\n0 300 A\n"
    "300 500 B\n.\n\"*/s1_c.lab\"\n0 100 A\n100 900 C\n.\n";
// Two alternatives for s1_a (the second is right), an empty s1_c (HTK
// skips it without a word).
const char* kHyp =
    "#!MLF!#\n\"*/s1_a.rec\"\nQ\n///\nA\nB\nC\n.\n\"*/s2_b.rec\"\n0 200 A -5\n200 300 A 3\n"
    "300 500 C 7\n.\n\"*/s1_c.rec\"\n.\n";

struct SmallSet {
  TempDir d;
  SmallSet() {
    spit(d / "ref.mlf", kRef);
    spit(d / "hyp.mlf", kHyp);
    spit(d / "list", "A\nB\nC\n");
  }
};

}  // namespace

TEST(HResultsGolden, FormatsOutputsMatchHtk) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plain", ""},       {"p", "-p"},       {"t", "-t"},
      {"f", "-f"},         {"h", "-h"},       {"h_p", "-h -p"},
      {"n", "-n"},         {"e", "-e '?\?\?' SIL -e '?\?\?' REL -e PoS PoH"},
      {"k", "-k 'spk%_*'"}};
  for (const auto& [name, opts] : cases) {
    std::string args = "-A " + opts + (opts.empty() ? "" : " ") +
                       "-I hresults/ref.mlf hresults/labels.lst hresults/hyp.mlf";
    expect_like_htk(args, golden("formats"), slurp(golden("formats/hresults/" + name + ".txt")));
  }
}

TEST(HResultsGolden, RecipeResultsMatchHtk) {
  TempDir d;
  std::filesystem::create_directory_symlink(golden("corpus"), d / "corpus");
  for (const char* f : {"models.lst", "rec.mlf"})
    std::filesystem::copy_file(golden(std::string("htk/") + f), d / f);
  const std::string tail = "-I corpus/ref.mlf models.lst rec.mlf";
  expect_like_htk("-A " + tail, d.path(), slurp(golden("htk/results.txt")));
  expect_like_htk("-A -p " + tail, d.path(), slurp(golden("htk/results_conf.txt")));
  expect_like_htk("-A -e '?\?\?' SIL -e '?\?\?' REL -e '?\?\?' GARB " + tail, d.path(),
                  slurp(golden("htk/results_grasp.txt")));
}

TEST(HResults, BestAlternativeCaseContextsSpeakersLikeHtk) {
  SmallSet s;
  expect_like_htk("-d 2 -c -s -f -t -p -k 's%_*' -I ref.mlf list hyp.mlf", s.d.path(),
                  R"(------------------------ Sentence Scores --------------------------
=========================== HTK Results Analysis =============================
  Date: Sun Dec 13 09:44:59 2026
  Ref : ref.mlf
  Rec : hyp.mlf
------------------------------- File Results ---------------------------------
s1_a.rec:  100.00(100.00)  [H=   3, D=  0, S=  0, I=  0, N=  3]
s2_b.rec:   50.00(  0.00)  [H=   1, D=  0, S=  1, I=  1, N=  2]
Aligned transcription: s2_b.lab vs s2_b.rec
 LAB:   A B 
 REC: A A C 
------------------------------ Speaker Results -------------------------------
spkr: %Corr( %Acc )  [ Hits, Dels, Subs, Ins, #Words] %S.Corr [ #Sent ]
------------------------------------------------------------------------------
1: 100.00(100.00)  [H=   3, D=  0, S=  0, I=  0, N=   3] 100.00 [N=  1]
2:  50.00(  0.00)  [H=   1, D=  0, S=  1, I=  1, N=   2]   0.00 [N=  1]
------------------------------ Overall Results -------------------------------
SENT: %Correct=50.00 [H=1, S=1, N=2]
WORD: %Corr=80.00, Acc=60.00 [H=4, D=0, S=1, I=1, N=5]
----------------------------- Confusion Matrix -------------------------------
       A   B   C  Del [ %c / %e]
   A   2   0   0    0
   B   0   1   1    0 [50.0/20.0]
   C   0   0   1    0
Ins    1   0   0
==============================================================================
)");
}

TEST(HResults, NistFileAndSpeakerLayoutLikeHtk) {
  SmallSet s;
  expect_like_htk("-h -f -k '*%_?' -I ref.mlf list hyp.mlf", s.d.path(),
                  R"(    ,-------------------------------------------------------------.
    | HTK Results Analysis at Sun Dec 13 09:45:00 2026            |
    | Ref: ref.mlf                                                |
    | Rec: hyp.mlf                                                |
    |-------------------------------------------------------------|
    |      FILE       |  Corr    Sub    Del    Ins    Err         |
    |-------------------------------------------------------------|
    |        s1_a.rec |   0.00  33.33  66.67   0.00 100.00        |
    |-------------------------------------------------------------|
    |        s2_b.rec |  50.00  50.00   0.00  50.00 100.00        |
    |-------------------------------------------------------------|
    |    SPKR | # Snt |  Corr    Sub    Del    Ins    Err  S. Err |
    |=============================================================|
    | Sum/Avg |    2  |  20.00  40.00  40.00  20.00 100.00 100.00 |
    `-------------------------------------------------------------'

** Speaker Pattern '*%_?' Failed 2 Times **

)");
}

TEST(HResults, WordSpottingLikeHtk) {
  TempDir d;
  spit(d / "list", "A\nB\nC\n");
  spit(d / "ref.mlf",
       "#!MLF!#\n\"*/u_0.lab\"\n0 14000000 A\n14000000 42000000 A\n42000000 62000000 B\n"
       "62000000 69000000 A\n69000000 74000000 A\n74000000 96000000 B\n.\n\"*/u_1.lab\"\n"
       "0 10000000 A\n10000000 24000000 B\n24000000 52000000 C\n52000000 59000000 B\n"
       "59000000 74000000 C\n74000000 91000000 C\n.\n\"*/u_2.lab\"\n0 11000000 C\n"
       "11000000 29000000 B\n29000000 43000000 C\n43000000 62000000 B\n62000000 74000000 A\n"
       "74000000 87000000 B\n.\n");
  spit(d / "hyp.mlf",
       "#!MLF!#\n\"*/u_0.rec\"\n62000000 69000000 A -27.6\n74000000 96000000 A -26.0\n.\n"
       "\"*/u_1.rec\"\n1000000 10000000 A -67.6\n74000000 91000000 C -22.2\n.\n\"*/u_2.rec\"\n"
       "11000000 29000000 B -48.5\n28000000 43000000 B -84.7\n61000000 74000000 A -61.5\n.\n");
  expect_like_htk("-w -f -u 0.002 -I ref.mlf list hyp.mlf", d.path(),
                  R"(====================== HTK Results Analysis =======================
  Date: Sun Dec 13 09:45:13 2026
  Ref : ref.mlf
  Rec : hyp.mlf
------------------------ ROC Information --------------------------

      KeyWord:    0    1    2    3    4    5    6    7    8    9   10
            A:  0.0 50.0 50.0 50.0 50.0 50.0 50.0 50.0 50.0 50.0 50.0
            B: 14.3 14.3 14.3 14.3 14.3 14.3 14.3 14.3 14.3 14.3 14.3
            C: 20.0 20.0 20.0 20.0 20.0 20.0 20.0 20.0 20.0 20.0 20.0
      Overall:  2.8 27.8 27.8 27.8 27.8 27.8 27.8 27.8 27.8 27.8 27.8
------------------------ Figures of Merit -------------------------

      KeyWord:    #Hits     #FAs  #Actual      FOM
            A:        3        1        6    48.69
            B:        1        1        7    14.29
            C:        1        0        5    20.00
      Overall:        5        2       18    27.34

-------------------------------------------------------------------
)");
}

TEST(HResults, LabelFilesBesideRecFilesAndEmptyReference) {
  TempDir d;
  spit(d / "list", "A\nB\n");
  spit(d / "a.rec", "A\nB\n");
  spit(d / "a.lab", "A\n");
  spit(d / "b.rec", "A\n");
  spit(d / "b.lab", "A\n///\nB\n");
  auto r = hresults("-f list a.rec b.rec", d.path());
  EXPECT_EQ(r.status, 0);
  // -f prints the header at the first file, when only a.rec is known.
  EXPECT_NE(r.out.find("  Ref : \n  Rec : a.rec\n----"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a.rec:  100.00(  0.00)  [H=   1, D=  0, S=  0, I=  1, N=  1]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("WORD: %Corr=100.00, Acc=50.00 [H=2, D=0, S=0, I=1, N=2]"),
            std::string::npos)
      << r.out;
}

TEST(HResults, ErrorsAndWarnings) {
  SmallSet s;
  auto r = hresults("", s.d.path());
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("USAGE: HResults [options] labelList recFiles..."), std::string::npos);
  r = hresults("-I ref.mlf nolist hyp.mlf", s.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3310]"), std::string::npos) << r.err;
  r = hresults("-k 'spk_*' -I ref.mlf list hyp.mlf", s.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("HResults: Speaker mask missing speaker"), std::string::npos) << r.err;
  r = hresults("-u 0.0001 -w list hyp.mlf", s.d.path());
  EXPECT_NE(r.err.find("GetChkedFlt: Float arg out of range in u option"), std::string::npos);
  r = hresults("-Y list hyp.mlf", s.d.path());
  EXPECT_NE(r.err.find("ERROR [+3319]  HResults: Unknown switch Y"), std::string::npos) << r.err;
  // Label missing from the list: -p needs its index (HTK: after printing
  // the aligned transcription).
  spit(s.d / "list2", "A\nB\n");
  r = hresults("-p -I ref.mlf list2 hyp.mlf", s.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3331]  Index: Label x-C+d not in list[0 of 2]"), std::string::npos)
      << r.err;
  // No reference for a recognised file.
  spit(s.d / "other.mlf", "#!MLF!#\n\"*/zz.rec\"\nA\n.\n");
  r = hresults("-I ref.mlf list other.mlf", s.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+6510]  LOpen: Unable to open label file zz.lab"),
            std::string::npos)
      << r.err;
  r = hresults("-I ref.mlf list", s.d.path());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "No transcriptions found\n");
  // Options end at the label list: a later switch is an error, after the
  // files before it were scored.
  r = hresults("-I ref.mlf list hyp.mlf -f", s.d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3319]  HResults: recognition output file name expected"),
            std::string::npos)
      << r.err;
  r = hresults("-m 1 -I ref.mlf list hyp.mlf", s.d.path());
  EXPECT_NE(r.out.find("\n** HResults terminated after 1 files **\n\n"), std::string::npos);
}

TEST(HResults, AuxLevelsFromConfigLikeHtk) {
  TempDir d;
  spit(d / "ref.mlf",
       "#!MLF!#\n\"*/a.lab\"\n0 1 s1 W1\n1 2 s2\n2 3 s3 W2\n.\n\"*/b.lab\"\n0 1 s1 W3\n.\n");
  spit(d / "hyp.mlf", "#!MLF!#\n\"*/a.rec\"\n0 1 x W1\n1 3 y W3\n.\n\"*/b.rec\"\n0 1 s1 W1\n.\n");
  spit(d / "list", "W1\nW2\nW3\ns1\n");
  spit(d / "cfg", "REFLEVEL=1\nTESTLEVEL=1\n");
  expect_like_htk("-C cfg -I ref.mlf list hyp.mlf", d.path(),
                  R"(====================== HTK Results Analysis =======================
  Date: Sun Dec 13 10:53:57 2026
  Ref : ref.mlf
  Rec : hyp.mlf
------------------------ Overall Results --------------------------
SENT: %Correct=0.00 [H=0, S=2, N=2]
WORD: %Corr=33.33, Acc=33.33 [H=1, D=0, S=2, I=0, N=3]
===================================================================
)");
}

TEST(HResults, TimitReferencesInLabelDirLikeHtk) {
  TempDir d;
  std::filesystem::create_directory(d / "labs");
  spit(d / "list", "A\nB\n");
  spit(d / "u1.rec", "0 100 A\n100 200 B\n");
  spit(d / "u2.rec", "0 100 B\n");
  spit(d / "labs/u1.phn", "0 1600 A\n1600 3200 B\n");
  spit(d / "labs/u2.phn", "0 1600 A\n");
  expect_like_htk("-f -t -L labs -X phn -G TIMIT -g HTK list u1.rec u2.rec", d.path(),
                  R"(------------------------ Sentence Scores --------------------------
====================== HTK Results Analysis =======================
  Date: Sun Dec 13 10:53:57 2026
  Ref : labs
  Rec : u1.rec
-------------------------- File Results ---------------------------
u1.rec:  100.00(100.00)  [H=   2, D=  0, S=  0, I=  0, N=  2]
u2.rec:    0.00(  0.00)  [H=   0, D=  0, S=  1, I=  0, N=  1]
Aligned transcription: labs/u2.phn vs u2.rec
 LAB: A 
 REC: B 
------------------------ Overall Results --------------------------
SENT: %Correct=50.00 [H=1, S=1, N=2]
WORD: %Corr=66.67, Acc=66.67 [H=2, D=0, S=1, I=0, N=3]
===================================================================
)");
}

TEST(HResults, TracesAlternativesAndSpeakersLikeHtk) {
  SmallSet s;
  auto r = hresults("-T 6 -d 2 -k 's%_*' -I ref.mlf list hyp.mlf", s.d.path());
  EXPECT_EQ(r.status, 0) << r.err;
  // HTK 3.4.1's first lines for the same run.
  EXPECT_EQ(r.out.substr(0, r.out.find("=====")),
            "s1_a.rec:  3  2\nFinding speaker for s1_a.rec :speaker is 1\n"
            "s2_b.rec:  2\nFinding speaker for s2_b.rec :speaker is 2\n");
}
