// HLEd against HTK 3.4.1: every expected text below is what HTK's HLEd
// wrote for the same script and labels (run by hand on these inputs), so
// the tests check HTK's behaviour, not ours. Plus script and edit errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "htkio/base/strings.h"
#include "tests/support/testing.h"
#include "transcription/editing/edit_script.h"
#include "transcription/editing/label_edit.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;
using ghtk::test::run;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;
using ghtk::test::tool;

namespace {

struct HtkCase {
  const char* name;
  std::map<std::string, std::string> files;  // inputs
  const char* script;
  const char* args;    // options before the script
  const char* labels;  // label file arguments
  std::map<std::string, std::string> expected;  // output files HTK wrote
  const char* stdout_text;                       // HTK's stdout ("HLEd" for its path)
};

const std::vector<HtkCase>& htk_cases() {
  static const std::vector<HtkCase> cases = {
      {"ContextsSequencesAndFinds",
       {{"a.lab", "0 100000 sil\n100000 300000 a\n300000 400000 b\n400000 600000 a\n600000 700000 sil\n"},
       {"b.lab", "b\na\na\nc\n"}},
       "# contexts\nDC L sil b\nDC R a sil\nSB sil\nCH x L a R\nCH y * a *\nCH z * b *\nFI L a *\nFI * a R\nRE q c\nDE y\n",
       "-i out.mlf",
       "a.lab b.lab",
       {{"out.mlf", R"(#!MLF!#
"a.lab"
0 100000 sil
300000 400000 z
600000 700000 sil
.
"b.lab"
z
q
.
)"}},
       "Find Totals:\n    0  *-a+R\n    0  L-a+*\n"},
      {"MergeSortFillInsertExpand",
       {{"m.lab", "300 400 c\n0 100 a_b\n100 200 b\n250 300 c\n500 900 x_y_z -3\n"}},
       "SO\nME bc b c\nFG gap\nIS s0 s1\nEX\n",
       "-g 40.0 -i out.mlf",
       "m.lab",
       {{"out.mlf", R"(#!MLF!#
"m.lab"
0 0 s0 0.000000
0 50 a 0.000000
50 100 b 0.000000
100 300 bc 0.000000
300 400 c 0.000000
400 500 gap 0.000000
500 633 x -3.000000
633 767 y 0.000000
767 900 z 0.000000
900 900 s1 0.000000
.
)"}},
       ""},
      {"TriphonesWithBoundaries",
       {{"t.lab", "sil\na\nsp\nb\nc\nsil\n"}},
       "WB sil\nNB sp\nTC\n",
       "-i out.mlf",
       "t.lab",
       {{"out.mlf", R"(#!MLF!#
"t.lab"
sil
a+b
a-sp+b
a-b+c
b-c
sil
.
)"}},
       ""},
      {"LeftRightContextsWithEnds",
       {{"t.lab", "sil\na\nsp\nb\nc\nsil\n"},
       {"u.lab", "a\n"}},
       "NB sp\nLC #\nRC\n",
       "-i out.mlf",
       "t.lab u.lab",
       {{"out.mlf", R"(#!MLF!#
"t.lab"
#-sil
sil-a+a-sp
a-sp+a-b
a-b+b-c
b-c+c-sil
c-sil
.
"u.lab"
#-a
.
)"}},
       ""},
      {"TriphonesWithEndLabelsAndStrip",
       {{"t.lab", "s-a+b\nx-b\nc+d\n"}},
       "IT\nRE k a b\nIT\nDE c+d\nTC <s> </s>\n",
       "-i out.mlf",
       "t.lab",
       {{"out.mlf", R"(#!MLF!#
"t.lab"
<s>-k+k
k-k+</s>
.
)"}},
       ""},
      {"LevelsEditedAndMerged",
       {{"l.lab", "0 100 s1 -1 A 2 W1\n100 200 s2 -2\n200 300 s3 -3 B 4\n300 400 s4 -4 C 5 W2\n400 500 s5 -5\n"}},
       "RE t s2\nML 2\nRE Q B\nML 3\nRE V W2\nML 1\nDE s5\n",
       "-i out.mlf",
       "l.lab",
       {{"out.mlf", R"(#!MLF!#
"l.lab"
0 100 s1 -1.000000 A 2.000000 W1
100 200 t -2.000000
200 300 s3 -3.000000 Q 4.000000
300 400 s4 -4.000000 C 5.000000 V
.
)"}},
       ""},
      {"LevelsDeletedAndSplit",
       {{"l.lab", "0 100 s1 -1 A 2 W1\n100 200 s2 -2\n200 300 s3 -3 B 4\n300 400 s4 -4 C 5 W2\n400 500 s5 -5\n"}},
       "DL 2\nSP\n",
       "-i out.mlf",
       "l.lab",
       {{"out.mlf", R"(#!MLF!#
"l.lab"
0 100 s1 -1.000000
100 200 s2 -2.000000
200 300 s3 -3.000000
300 400 s4 -4.000000
400 500 s5 -5.000000
///
0 300 W1
300 500 W2
.
)"}},
       ""},
      {"TopLevelDeleted",
       {{"l.lab", "0 100 s1 -1 A 2 W1\n100 200 s2 -2\n200 300 s3 -3 B 4\n300 400 s4 -4 C 5 W2\n400 500 s5 -5\n"}},
       "DL\nRE Z A\nML 5\nRE never A\n",
       "-i out.mlf",
       "l.lab",
       {{"out.mlf", R"(#!MLF!#
"l.lab"
0 200 Z 2.000000 W1 0.000000
200 300 B 4.000000
300 500 C 5.000000 W2 0.000000
.
)"}},
       " WARNING [-1231]  EditLevel: Level 5 does not exist in HLEd\n"},
      {"NoTimesMonophonesNewLabelList",
       {{"n.lab", "0 10 a-b+c 1\n10 20 '5'\n20 30 b-c\n///\n0 10 c\n"}},
       "RE 7 c\n",
       "-b -m -n new.lst -i out.mlf",
       "n.lab",
       {{"out.mlf", R"(#!MLF!#
"n.lab"
b 1.000000
5 0.000000
7 0.000000
///
7
.
)"},
       {"new.lst", R"(b
)"}},
       ""},
      {"DictionaryExpansion",
       {{"w.lab", "0 1000000 hello\n1000000 2000000 world 5\n"},
       {"dict", "hello h e l o\nhello h a l o\nworld w o r l d\n"}},
       "EX\n",
       "-d dict -i out.mlf",
       "w.lab",
       {{"out.mlf", R"(#!MLF!#
"w.lab"
0 250000 h 0.000000
250000 500000 e 0.000000
500000 750000 l 0.000000
750000 1000000 o 0.000000
1000000 1200000 w 5.000000
1200000 1400000 o 0.000000
1400000 1600000 r 0.000000
1600000 1800000 l 0.000000
1800000 2000000 d 0.000000
.
)"}},
       ""},
      {"MlfInputOutputNames",
       {{"in.mlf", "#!MLF!#\n\"*/q.lab\"\nA\n.\n\"x/r.lab\"\nB\n.\n"}},
       "RE C A\n",
       "-X rec -i out.mlf",
       "in.mlf",
       {{"out.mlf", R"(#!MLF!#
"q.rec"
C
.
"x/r.rec"
B
.
)"}},
       ""},
      {"OldSingleLetterCommands",
       {{"o.lab", "a\nb\nc\n"}},
       "R z a\nD c\nT\n",
       "-i out.mlf",
       "o.lab",
       {{"out.mlf", R"(#!MLF!#
"o.lab"
z
b
.
)"}},
       ""},
      {"TimitInputEspsOutputFile",
       {{"t.phn", "0 1600 h#\n1600 3201 sh\n"}},
       "RE sil h#\n",
       "-G TIMIT -P ESPS -l out",
       "t.phn",
       {{"out/t.lab", R"(#
0.100000 121 sil
0.200063 121 sh
)"}},
       ""},
  };
  return cases;
}

}  // namespace

TEST(HLEdTool, OutputsMatchHtk) {
  std::string dir = dir_of(tool("HLEd"));
  for (const HtkCase& c : htk_cases()) {
    TempDir d;
    for (const auto& [name, text] : c.files) spit(d / name, text);
    spit(d / "s.led", c.script);
    std::filesystem::create_directory(d / "out");
    auto r = run("PATH='" + dir + "':\"$PATH\" HLEd " + std::string(c.args) + " s.led " + c.labels,
                 d.path());
    EXPECT_EQ(r.status, 0) << c.name << ": " << r.err;
    EXPECT_EQ(r.out, c.stdout_text) << c.name;
    for (const auto& [name, text] : c.expected) EXPECT_EQ(slurp(d / name), text) << c.name << " " << name;
  }
}

namespace {

// Runs our HLEd on one label file "a\nb\n" with the given script text.
test::RunResult hled_on_ab(const TempDir& d, const std::string& script,
                           const std::string& opts = "") {
  spit(d / "a.lab", "a\nb\n");
  spit(d / "s.led", script);
  return run("'" + tool("HLEd") + "' " + opts + " -i out.mlf s.led a.lab", d.path());
}

std::string eleven_wb() {
  std::string s;
  for (int i = 0; i < 11; ++i) s += "WB a\n";
  return s;
}

}  // namespace

TEST(HLEdTool, ErrorsAsHtk) {
  // Each script and the error HTK 3.4.1 gives for it.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"XX a\n", "ERROR [+1230]  ReadCmd: Unknown command XX at line 1/col 4/char 3 in s.led"},
      {"DE a", "ERROR [+1230]  ReadLabId: string arg expected at line 1/col 5/char 4 in s.led"},
      {"CH a b\n", "ERROR [+1230]  ReadScript: CH must have 4 arguments"},
      {"FI a b\n", "ERROR [+1230]  ReadScript: FI must have 3 args"},
      {"LC a b\n", "ERROR [+1230]  ReadScript: LC/RC command has too many args"},
      {"TC a b c\n", "ERROR [+1230]  ReadScript: TC command has too many args"},
      {"FG\n", "ERROR [+1230]  ReadScript: FG must have 1 arg"},
      {"IS a\n", "ERROR [+1230]  ReadScript: IS must have 2 args"},
      {"ML 0\n", "ERROR [+1230]  ReadScript: ML must have 1 arg between 1 and 99"},
      {"DL x\n", "ERROR [+1230]  ReadScript: DL arg must be between 1 and 99"},
      {"DL 1 2\n", "ERROR [+1230]  ReadScript: DL can have at most 1 arg"},
      {"CH z L a *\n", "ERROR [+1230]  GetContext: Context L not defined by DC command"},
      {"ML 2\nEX\n", "ERROR [+1231]  EditFile: Cannot perform EX/FG/IS on level>1"},
      {eleven_wb(), "ERROR [+1231]  ReadScript: too many W commands"},
      {"DL\n", "ERROR [+1231]  DeleteLevel: Cannot delete last levels"},
      {"DE \"abc\n", "ERROR [+5013]  ReadString: File end within quoted string"},
  };
  for (const auto& [script, error] : cases) {
    TempDir d;
    auto r = hled_on_ab(d, script);
    EXPECT_NE(r.status, 0) << script;
    EXPECT_NE(r.err.find(error), std::string::npos) << script << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(d / "out.mlf")) << script;
  }
  TempDir d;
  auto r = hled_on_ab(d, "ML 2\nDE a\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, " WARNING [-1231]  EditLevel: Level 2 does not exist in HLEd\n");
  EXPECT_EQ(slurp(d / "out.mlf"), "#!MLF!#\n\"a.lab\"\na\nb\n.\n");  // nothing done after it
}

TEST(HLEdTool, OptionAndFileErrors) {
  TempDir d;
  auto r = hled_on_ab(d, "RE a b\n", "-g 5");
  EXPECT_NE(r.err.find("ERROR [+1219]  HLEd: Min fill gap expected (100ns units)"),
            std::string::npos);
  r = hled_on_ab(d, "EX\n", "-d nodict");
  EXPECT_NE(r.err.find("ERROR [+1213]  HLEd: ReadDict failed"), std::string::npos) << r.err;
  spit(d / "dict", "x y\n");
  r = hled_on_ab(d, "EX\n", "-d dict");
  EXPECT_NE(r.err.find("ERROR [+1232]  NumParts: Cannot find word a in dictionary"),
            std::string::npos);
  r = run("'" + tool("HLEd") + "' nosuch.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1210]"), std::string::npos);
  r = run("'" + tool("HLEd") + "' -i out.mlf s.led nosuch.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+6510]  LOpen: Unable to open label file nosuch.lab"),
            std::string::npos);
  spit(d / "lv.lab", "0 1 a A\n1 2 b B\n");
  spit(d / "so.led", "SO\nDE a\nSO\n");
  r = run("'" + tool("HLEd") + "' -i out.mlf so.led lv.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1231]  EditFile: Cannot perform SO on multilevel"),
            std::string::npos);
  spit(d / "dl.led", "ML 2\nDL\nDL 1\n");
  r = run("'" + tool("HLEd") + "' -i out.mlf dl.led lv.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1231]  DeleteLevel: Cannot delete final level"),
            std::string::npos);
  r = run("'" + tool("HLEd") + "' -P ESPS -i out.mlf s.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+6572]  LSave: cant save to MLF in ESPS format"),
            std::string::npos);
  EXPECT_NE(r.err.find("ERROR [+1214]  EditFile: Cannot save file a.lab"), std::string::npos);
  r = run("'" + tool("HLEd") + "' -l no/such/dir s.led a.lab", d.path());
  EXPECT_NE(r.err.find("ERROR [+1214]  EditFile: Cannot save file no/such/dir/a.lab"),
            std::string::npos);
}

TEST(EditScript, CommandWordsArgumentsAndDefinitions) {
  EditScript s = parse_edit_script(
      "# comment\nDC L a b\nDC L c\nSB sil\nWB sp\nNB x\nSO\nSP\nDELETE a b\n  R z y\nSO EX\n"
      "FI * a L\nML 3\nDL\n",
      "s.led");
  EXPECT_TRUE(s.sort_first);
  EXPECT_TRUE(s.split_levels);
  EXPECT_EQ(*s.sent_marker, "sil");
  EXPECT_EQ(s.word_bounds, std::vector<std::string>{"sp"});
  EXPECT_EQ(s.non_bounds, std::vector<std::string>{"x"});
  EXPECT_EQ(s.context("L"), std::vector<std::string>{"c"});  // newest definition wins
  ASSERT_EQ(s.cmds.size(), 7u);
  EXPECT_EQ(s.cmds[0].op, EdOp::Delete);
  EXPECT_EQ(s.cmds[0].args, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.cmds[1].op, EdOp::Replace);
  EXPECT_EQ(s.cmds[2].op, EdOp::Sort);  // a later SO is a command; EX on its line too
  EXPECT_EQ(s.cmds[3].op, EdOp::Expand);
  EXPECT_EQ(s.cmds[4].find_index, 0);
  EXPECT_EQ(s.cmds[5].level, 3);
  EXPECT_EQ(s.cmds[6].level, 0);
  EXPECT_EQ(expect_htk_error([&] { s.context("Q"); }).code(), 1230);
}
