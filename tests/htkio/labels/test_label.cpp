// Label file text: HTK, TIMIT and ESPS reading, HTK writing, HLABEL
// options. Expected texts were written by HTK 3.4.1 (HLEd with an empty
// edit script, which loads and saves each label file unchanged).
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/labels/label.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

void expect_error(const std::string& text, const std::string& origin, LabelFormat fmt, int code,
                  const std::string& part) {
  HtkError e = expect_htk_error([&] { parse_label_text(text, origin, fmt); });
  EXPECT_EQ(e.code(), code) << text;
  EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
}

}  // namespace

TEST(Label, ParsesHtkFieldsLikeHtk) {
  std::string text =
      "sil\n100 a 1.5\n200 300 b -2.25 B 3 W\n300 400 c 0 C\n\"d e\" x\n///\n0 50 \\101bc\n";
  Transcription t = parse_label_text(text, "t1.lab");
  ASSERT_EQ(t.alternatives.size(), 2u);
  const auto& a = t.alternatives[0].labels;
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].start, -1);
  EXPECT_EQ(a[0].end, -1);
  EXPECT_FALSE(a[0].score.has_value());
  EXPECT_EQ(a[1].start, 100);
  EXPECT_EQ(a[1].end, -1);
  EXPECT_DOUBLE_EQ(*a[1].score, 1.5);
  EXPECT_EQ(a[2].aux_names, (std::vector<std::string>{"B", "W"}));
  EXPECT_DOUBLE_EQ(*a[2].aux_scores[0], 3.0);
  EXPECT_FALSE(a[2].aux_scores[1].has_value());
  EXPECT_EQ(a[4].name, "d e");
  EXPECT_EQ(t.alternatives[0].max_aux(), 2u);
  EXPECT_EQ(t.alternatives[1].labels[0].name, "Abc");
  // HTK 3.4.1's output for the same file:
  EXPECT_EQ(format_label_text(t),
            "sil 0.000000\n100 a 1.500000\n200 300 b -2.250000 B 3.000000 W\n"
            "300 400 c 0.000000 C 0.000000\nd e 0.000000 x 0.000000\n///\n0 50 Abc\n");
}

TEST(Label, ScoresPrintAsHtkSinglePrecision) {
  Transcription t = parse_label_text("0 6700000 SIL 4693.169922\n", "r");
  EXPECT_EQ(format_label_text(t), "0 6700000 SIL 4693.169922\n");
  t.alternatives[0].labels[0].score = 4693.16992187;  // a double HTK would round to float
  EXPECT_EQ(format_label_text(t), "0 6700000 SIL 4693.169922\n");
}

TEST(Label, ReadsWindowsLineEndsAndTabs) {
  Transcription t = parse_label_text("0\t10 a\r\n10 20 b\r\n", "w");
  ASSERT_EQ(t.first().labels.size(), 2u);
  EXPECT_EQ(t.first().labels[1].start, 10);
  EXPECT_EQ(t.first().labels[1].name, "b");
}

TEST(Label, EmptyTextHasNoAlternatives) {
  Transcription t = parse_label_text("\n\n", "e");
  EXPECT_TRUE(t.alternatives.empty());
  HtkError e = expect_htk_error([&] { t.first(); });
  EXPECT_EQ(e.code(), 6570);
}

TEST(Label, QuotedNumbersAreNames) {
  Transcription t = parse_label_text("0 10 '123'\n", "q");
  EXPECT_EQ(t.first().labels[0].name, "123");
  EXPECT_EQ(format_label_text(t), "0 10 123\n");
}

TEST(Label, NamesStartingWithQuotesAreQuotedOnOutput) {
  Label l;
  l.name = "\"x";
  Transcription t;
  t.alternatives.push_back({{l}});
  EXPECT_EQ(format_label_text(t), "'\"x'\n");
  EXPECT_EQ(parse_label_text(format_label_text(t), "rt").first().labels[0].name, "\"x");
}

TEST(Label, DotLineEndsTextInMlfMode) {
  LabelOptions o;
  Transcription t = parse_label_text("0 1 a\n.\n", "m", o, 1, true);
  EXPECT_EQ(t.first().labels.size(), 1u);
  // Without MLF mode "." is a label name.
  EXPECT_EQ(parse_label_text("0 1 a\n.\n", "m").first().labels.size(), 2u);
}

TEST(Label, HtkErrorsNameFileAndLine) {
  expect_error("0 10 a\n100 200\n", "bad.lab", LabelFormat::HTK, 6550,
               "Label Name Expected (line 2 of bad.lab)");
  expect_error("a 1 2\n", "bad.lab", LabelFormat::HTK, 6550, "Aux Label Name Expected (line 1");
  expect_error("a\n\nb\n", "bad.lab", LabelFormat::HTK, 6550,
               "Junk at end of HTK transcription (line 3 of bad.lab)");
  expect_error("0 1 \"abc\n", "bad.lab", LabelFormat::HTK, 5013, "line 1 of bad.lab");
  std::string many = "a";
  for (int i = 0; i < 99; ++i) many += " x";
  expect_error(many + "\n", "bad.lab", LabelFormat::HTK, 6570, "Too many auxiliary");
}

TEST(Label, TimitTimesAreSamplesAt16kHz) {
  Transcription t = parse_label_text("0 1600 h#\n1600 3201 sh\n3201 4000 ix\n", "t.phn",
                                     LabelFormat::TIMIT);
  EXPECT_EQ(format_label_text(t), "0 1000000 h#\n1000000 2000625 sh\n2000625 2500000 ix\n");
}

TEST(Label, TimitErrors) {
  expect_error("0 a\n", "t.phn", LabelFormat::TIMIT, 6552, "End Time expected");
  expect_error("0 100\n", "t.phn", LabelFormat::TIMIT, 6552, "Label Name expected");
}

TEST(Label, EspsLabelsChainEndTimes) {
  Transcription t = parse_label_text(
      "signal foo\nnfields 1\n#\n0.138375 121 h#\n0.2 121 sh\n0.25000005 121 ix\n", "e.lab",
      LabelFormat::ESPS);
  EXPECT_EQ(format_label_text(t), "0 1383750 h#\n1383750 2000000 sh\n2000000 2500000 ix\n");
}

// A vertical tab or form feed is white space that ends a word but is not
// skipped before one: HTK makes it the first character of the next word
// (a parser that skipped nothing and took nothing looped for ever).
TEST(Label, EspsWordMayStartWithVerticalTab) {
  Transcription t = parse_label_text("signal x\ncolor 121\vfield 1\n#\n0.10 121 iy\n0.2 121 \vb\n",
                                     "v.lab", LabelFormat::ESPS);
  EXPECT_EQ(format_label_text(t), "0 1000000 iy\n1000000 2000000 \\013b\n");
}

TEST(Label, EspsErrors) {
  expect_error("signal foo\n", "e", LabelFormat::ESPS, 6553, "Unexpected EOF");
  expect_error("signal x\nnfields 2\n#\n", "e", LabelFormat::ESPS, 6553, "single field");
  expect_error("signal x\nnfields x\n#\n", "e", LabelFormat::ESPS, 6553, "Expecting field number");
  expect_error("#\n0.1 121 1.5\n", "e", LabelFormat::ESPS, 6553, "Expecting label string");
  expect_error("#\n0.1 121 a b\n", "e", LabelFormat::ESPS, 6553, "End-of-line expected");
}

TEST(Label, EspsOutput) {
  Transcription t = parse_label_text("0 1383750 h#\n1383750 2000000 sh\n", "x");
  LabelOptions o;
  o.target_format = LabelFormat::ESPS;
  EXPECT_EQ(format_label_text(t, o), "#\n0.138375 121 h#\n0.200000 121 sh\n");
  t.alternatives.push_back(t.alternatives[0]);
  EXPECT_EQ(expect_htk_error([&] { format_label_text(t, o); }).code(), 6572);
}

TEST(Label, TransLevKeepsOneLevelSpanningItsLabels) {
  LabelOptions o;
  o.trans_lev = 3;
  Transcription t = parse_label_text(
      "0 100 s1 -1 A 2 W1\n100 200 s2 -2\n200 300 s3 -3 B 4\n300 400 s4 -4 C 5 W2\n"
      "400 500 s5 -5\n",
      "a.lab", o);
  EXPECT_EQ(format_label_text(t), "0 300 W1\n300 500 W2\n");
  o.trans_lev = 4;
  HtkError e = expect_htk_error([&] { parse_label_text("0 1 a B\n", "a.lab", o); });
  EXPECT_EQ(e.code(), 6570);
}

TEST(Label, TransAltStripAndTimeScale) {
  Config c;
  c.load_text("TRANSLEV=2\nTRANSALT=2\nSTRIPTRIPHONES=T\nHTKLABELTIMESCALE=2.5\n", "cfg");
  LabelOptions o = LabelOptions::from_config(c);
  Transcription t = parse_label_text("x\n///\n1 2 a-b+c 3 q-r\n3 4 d+e\n///\nz\n", "alt.lab", o);
  EXPECT_EQ(format_label_text(t, o), "1 4 r\n");
}

TEST(Label, FormatNames) {
  EXPECT_EQ(label_format_from_string("TIMIT"), LabelFormat::TIMIT);
  EXPECT_EQ(expect_htk_error([] { label_format_from_string("NIST"); }).code(), 6572);
}

TEST(Label, PatternsAndMasks) {
  EXPECT_TRUE(pattern_match("a/b/u1_001.lab", "*/u1_*.lab"));
  EXPECT_TRUE(pattern_match("x.lab", "?.lab"));
  EXPECT_FALSE(pattern_match("xy.lab", "?.lab"));
  EXPECT_FALSE(pattern_match("a%b", "a?"));
  std::string spk;
  EXPECT_TRUE(mask_match("*/%%%%_*", "dir/spkA_001.rec", &spk));
  EXPECT_EQ(spk, "spkA");
  EXPECT_FALSE(mask_match("*/%%%%_*", "spkA_001.rec", &spk));
}

// Times beyond 64 bits of 100 ns used to overflow (undefined behaviour)
// and lose the label's times; they are an error naming the line.
TEST(Label, TimesOutOfRangeAreAnError) {
  expect_error("0 100 a\n1e30 2e30 b\n", "big.lab", LabelFormat::HTK, 6550, "Label time 1e+30 out of range");
  expect_error("0 1e17 a\n", "big.phn", LabelFormat::TIMIT, 6552, "out of range");
  Transcription t = parse_label_text("0 9e18 a\n", "ok.lab");
  EXPECT_EQ(t.alternatives[0].labels[0].end, 9000000000000000000);
}

// A label that ends before it starts: HTK keeps it; it is an error here.
TEST(Label, StartAfterEndIsAnError) {
  expect_error("0 100 a\n300 200 b\n", "rev.lab", LabelFormat::HTK, 6550,
               "LoadHTKList: Label starts at 300, after its end 200");
  EXPECT_NO_THROW(parse_label_text("0 100 a\n100 100 b\n", "zero.lab"));  // zero length is fine
}
