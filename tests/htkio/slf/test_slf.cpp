// SLF reading and writing: HTK's field rules, round trips, sub-lattices,
// score bases, and every reader error (code, file and line).
#include <gtest/gtest.h>

#include <ostream>

#include <cmath>

#include "htkio/base/files.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/net_queries.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;

namespace {

TEST(Slf, GoldenRoundTripIsByteIdentical) {
  for (const char* f : {"htk/grasp.slf", "formats/hparse/alt_opt.slf", "formats/hparse/repeat.slf",
                        "formats/hparse/nested.slf"}) {
    std::string text = ghtk::test::slurp(golden(f));
    EXPECT_EQ(format_slf(parse_slf(text, f)), text) << f;
  }
}

TEST(Slf, ReadsGraspStructure) {
  Lattice lat = read_slf(golden("htk/grasp.slf"));
  EXPECT_EQ(lat.nodes.size(), 23u);
  EXPECT_EQ(lat.links.size(), 66u);
  EXPECT_EQ(lat.version, "1.0");
  EXPECT_EQ(lat.nodes[4].word, "PoS");
  EXPECT_TRUE(lat.nodes[0].is_null());
  EXPECT_EQ(lat.start_node(), 0);
  EXPECT_EQ(lat.end_node(), 1);
}

TEST(Slf, AnyFieldOrderAbbreviationsCommentsQuoting) {
  const char* text =
      "# a comment line\n"
      "VERSION=1.0 UTTERANCE=utt1\n"
      "lmscale=2.5 wdpenalty=-1.5 tscale=1.0\n"
      "N=3 L=2\n"
      "I=0 time=0.00 WORD=!NULL\n"
      "I=2 t=1.5 W='a b' v=2 s=tag\n"
      "I=1 W=\\\"x var=1\n"
      "J=1 E=2 S=1 lm=-0.5 a=-10.25 r=-0.1\n"
      "J=0 S=0 E=1 l=-1 d=:m1,0.1,-2:\n";
  Lattice lat = parse_slf(text, "t.slf");
  EXPECT_EQ(lat.utterance, "utt1");
  EXPECT_DOUBLE_EQ(lat.lmscale, 2.5);
  EXPECT_DOUBLE_EQ(lat.wdpenalty, -1.5);
  EXPECT_EQ(lat.nodes[2].word, "a b");
  EXPECT_EQ(lat.nodes[2].variant, 2);
  EXPECT_EQ(*lat.nodes[2].tag, "tag");
  EXPECT_DOUBLE_EQ(lat.nodes[2].time, 1.5);
  EXPECT_EQ(lat.nodes[1].word, "\"x");
  EXPECT_DOUBLE_EQ(lat.links[1].lm, -0.5);
  EXPECT_DOUBLE_EQ(lat.links[1].acoustic, -10.25);
  EXPECT_DOUBLE_EQ(lat.links[1].pron, -0.1);
  EXPECT_EQ(lat.links[0].align, ":m1,0.1,-2:");
  EXPECT_TRUE(lat.has_times && lat.has_variants && lat.has_tags && lat.has_lm && lat.has_acoustic);
  // Written back and read again: the same lattice.
  SlfWriteOptions all;
  all.times = all.variants = all.tags = all.lm = all.acoustic = all.pron = all.align = true;
  std::string out = format_slf(lat, all);
  EXPECT_NE(out.find("W=\\\"x"), std::string::npos) << out;
  EXPECT_NE(out.find("lmscale=2.50   wdpenalty=-1.50"), std::string::npos) << out;
  Lattice back = parse_slf(out, "back");
  EXPECT_EQ(format_slf(back, all), out);
  EXPECT_DOUBLE_EQ(back.lmscale, 2.5);
  EXPECT_EQ(back.nodes[1].word, "\"x");
}

TEST(Slf, ScoresInOtherBases) {
  Lattice lat = parse_slf("base=10.0\nN=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=1 l=-1.0 a=-2.0\n", "b");
  EXPECT_NEAR(lat.links[0].lm, -std::log(10.0), 1e-12);
  EXPECT_NEAR(lat.links[0].acoustic, -2 * std::log(10.0), 1e-12);
  SlfWriteOptions w;
  w.lm = w.acoustic = true;
  std::string out = format_slf(lat, w);
  EXPECT_NE(out.find("base=10.000000"), std::string::npos) << out;
  EXPECT_NE(out.find("l=-1.00"), std::string::npos) << out;
}

TEST(Slf, WordsOnLinksMoveToNodes) {
  Lattice lat = parse_slf("N=3 L=2\nJ=0 S=0 E=1 W=a\nJ=1 S=1 E=2 W=b\n", "w");
  EXPECT_EQ(lat.nodes[1].word, "a");
  EXPECT_EQ(lat.nodes[2].word, "b");
  EXPECT_TRUE(accepts(lat, {"a", "b"}));
}

TEST(Slf, SubLatticesRoundTripAndExpand) {
  const char* text =
      "VERSION=1.0\nSUBLAT=g\nN=4 L=4\nI=0 W=!NULL\nI=1 W=PoS\nI=2 W=PoH\nI=3 W=!NULL\n"
      "J=0 S=0 E=1\nJ=1 S=0 E=2\nJ=2 S=1 E=3\nJ=3 S=2 E=3\n.\n"
      "N=4 L=3\nI=0 W=SIL\nI=1 L=g\nI=2 W=REL\nI=3 W=SIL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\nJ=2 S=2 E=3\n";
  Lattice lat = parse_slf(text, "ml");
  ASSERT_EQ(lat.sublattices.size(), 1u);
  EXPECT_EQ(*lat.nodes[1].sublat, "g");
  std::string out = format_slf(lat);
  EXPECT_NE(out.find("SUBLAT=g\nN=4    L=4    \n"), std::string::npos) << out;
  EXPECT_NE(out.find(".\n\nN=4    L=3"), std::string::npos) << out;
  EXPECT_NE(out.find("L=g                   \n"), std::string::npos) << out;
  EXPECT_EQ(format_slf(parse_slf(out, "again")), out);
  std::set<WordSeq> want{{"SIL", "PoS", "REL", "SIL"}, {"SIL", "PoH", "REL", "SIL"}};
  EXPECT_EQ(word_sequences(lat, 6), want);
  EXPECT_TRUE(expand_sublattices(lat).sublattices.empty());
}

TEST(Slf, WriteIsAtomic) {
  ghtk::test::TempDir tmp;
  Lattice lat = read_slf(golden("formats/hparse/alt_opt.slf"));
  write_slf(tmp / "o.slf", lat);
  EXPECT_EQ(ghtk::test::slurp(tmp / "o.slf"), ghtk::test::slurp(golden("formats/hparse/alt_opt.slf")));
  EXPECT_THROW(write_slf(tmp / "no/such/dir/o.slf", lat), HtkError);
}

struct BadSlf {
  const char* text;
  int code;
  const char* message;
  int line;
};

// Test names show the expected message, not the struct's bytes.
void PrintTo(const BadSlf& b, std::ostream* os) { *os << b.message; }

class SlfErrors : public ::testing::TestWithParam<BadSlf> {};

TEST_P(SlfErrors, NamesCodeFileAndLine) {
  const BadSlf& b = GetParam();
  try {
    parse_slf(b.text, "bad.slf");
    FAIL() << "accepted: " << b.text;
  } catch (const HtkError& e) {
    std::string what = e.what();
    EXPECT_EQ(e.code(), b.code) << what;
    EXPECT_NE(what.find(b.message), std::string::npos) << what;
    EXPECT_NE(what.find("bad.slf, line " + std::to_string(b.line)), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, SlfErrors,
    ::testing::Values(
        BadSlf{"N=2 L=1\nI=0 W=a\nI=5 W=b\nJ=0 S=0 E=1\n", 8251, "does not contain node 5", 3},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=0 W=b\n", 8251, "Duplicate info for node 0", 3},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0\n", 8250, "Need to know S,E", 4},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=9\n", 8251, "does not contain end node 9", 4},
        BadSlf{"N=2 L=2\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=1\n", 8250, "1 Arcs unseen", 5},
        BadSlf{"N=3 L=1\nI=0 W=a\nI=1 W=b\nI=2 W=c\nJ=0 S=0 E=1\n", 8252, "2 start nodes", 6},
        BadSlf{"N=x L=1\n", 8250, "N field expects integer value", 1},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=1 l=abc\n", 8250, "expects numeric value", 4},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=1.5\n", 8250, "expects integer value", 4},
        BadSlf{"N=2 L=1\nI=0 L=nosuch\n", 8253, "SUBLAT nosuch not found", 2},
        BadSlf{"N=2 L=1\nI=0 W=\"a\n", 8250, "bad field value", 2},
        BadSlf{"N=2 L=1\nI=0 W=\n", 8250, "Field value expected", 2},
        BadSlf{"N=2 L=1\n!x\n", 8250, "Field name expected", 2},
        BadSlf{"VERSION=1.0\n", 8250, "Premature end of lattice file", 2},
        BadSlf{"N=2 L=1\nJ=0 S=0 E=1\n", 8250, "Need to know S,E [and W]", 2},
        BadSlf{"N=2 L=1\nI=0 W=a\nI=1 W=b\nJ=0 S=0 E=1 W=c\n", 8251, "different from node", 4}));

TEST(Slf, MissingFile) {
  try {
    read_slf("/nonexistent/x.slf");
    FAIL();
  } catch (const HtkError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.slf"), std::string::npos);
  }
}

}  // namespace

// HVite's lattices (written by HTK 3.4.1, tests/golden/nbest) read and written
// again with the same fields are the same bytes.
TEST(Slf, HtkDecoderLatticesRoundTrip) {
  SlfWriteOptions def;  // HVite's default fields: t v a l d (with durations and scores)
  def.times = def.variants = def.acoustic = def.lm = def.align = true;
  SlfWriteOptions with_pron = def;
  with_pron.pron = true;
  const std::pair<const char*, SlfWriteOptions> files[] = {
      {"lat/u2_test_001.lat", def}, {"lat/u1_test_003.lat", def}, {"fa/u2_test_001.lat", with_pron}};
  for (const auto& [name, opt] : files) {
    const std::string path = test::source(std::string("tests/golden/nbest/htk/") + name);
    EXPECT_EQ(format_slf(read_slf(path), opt), test::slurp(path)) << name;
  }
}

// Counts larger than the file can hold are format errors found before
// anything is allocated (N=2147483647 once asked for 292 GB), and counts
// beyond an int are refused rather than wrapped.
TEST(Slf, CountsAreCheckedAgainstTheFile) {
  const std::string body = "I=0 W=!NULL\nI=1 W=A\nJ=0 S=0 E=1\n";
  for (const char* head : {"N=2147483647 L=1\n", "N=2 L=100000000\n"}) {
    HtkError e = test::expect_htk_error([&] { parse_slf(head + body, "big.slf"); });
    EXPECT_EQ(e.code(), 8250) << head;
    EXPECT_NE(std::string(e.what()).find("cannot be held in the"), std::string::npos) << e.what();
  }
  HtkError e = test::expect_htk_error([&] { parse_slf("N=99999999999 L=1\n" + body, "big.slf"); });
  EXPECT_EQ(e.code(), 8250);
  EXPECT_NE(std::string(e.what()).find("N field value out of range"), std::string::npos) << e.what();
  EXPECT_EQ(parse_slf("N=2 L=1\n" + body, "ok.slf").nodes.size(), 2u);
}
