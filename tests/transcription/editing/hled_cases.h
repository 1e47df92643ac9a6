// HLEd cases with what HTK 3.4.1's HLEd wrote for them (run by hand on
// these inputs): the script, the command line, the label files and HTK's
// outputs. The tool test runs them through our HLEd, the engine test
// through LabelEditor, so both check HTK's behaviour, not ours.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace ghtk::test {

struct HtkCase {
  const char* name;
  std::map<std::string, std::string> files;  // inputs
  const char* script;
  const char* args;    // options before the script
  const char* labels;  // label file arguments
  std::map<std::string, std::string> expected;  // output files HTK wrote
  const char* stdout_text;                       // HTK's stdout ("HLEd" for its path)
};

inline const std::vector<HtkCase>& htk_cases() {
  static const std::vector<HtkCase> cases = {
      // HTKDemo's edfiles/edllabs.led: a command without its final newline
      // (HTK: `HLEd -T 1 -l out -n list lc.led a.lab`).
      {"CommandWithoutFinalNewline",
       {{"a.lab", "0 100 S\n100 200 C\n200 300 V\n300 400 S\n"}},
       "LC",
       "-T 1 -l out -n out/list",
       "a.lab",
       {{"out/a.lab", "0 100 S\n100 200 S-C\n200 300 C-V\n300 400 S\n"}, {"out/list", "S\nS-C\nC-V\n"}},
       "Editing file: a.lab\n   0 adds; 0 deletes; 0 replaces; 2 changes; 0 merges\n"},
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

}  // namespace ghtk::test
