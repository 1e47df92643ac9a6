// HBuild -w (word-pair grammar -> word network) against HTK 3.4.1: the
// expected networks below are HTK 3.4.1 HBuild's output for the same input.
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "lattice/wordnet/word_pair_grammar.h"
#include "tests/lattice/wordnet/word_pair_fixture.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

TEST(HBuildWordPairTool, BracketedAsHTK) {
  t::TempDir tmp;
  t::spit(tmp / "wp", t::kWpGrammar);
  t::spit(tmp / "wl", t::kWpWords);
  auto r = t::run(t::tool("HBuild") + " -T 1 -t SIL SIL -w " + tmp / "wp " + tmp / "wl " + tmp / "o.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  // HTK 3.4.1 with -t SIL SIL: the start and end nodes become SIL.
  std::string expected = t::kWpHtkNet;
  expected.replace(expected.find("I=0    W=!NULL "), 15, "I=0    W=SIL   ");
  expected.replace(expected.find("I=4    W=!NULL "), 15, "I=4    W=SIL   ");
  EXPECT_EQ(t::slurp(tmp / "o.slf"), expected);
  EXPECT_NE(r.out.find("Word-pair grammar " + tmp / "wp loaded"), std::string::npos) << r.out;
}

// Each malformed grammar: nonzero exit, message naming file and line, no
// output file.
TEST(HBuildWordPairTool, MalformedErrors) {
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {" REL\n", " GARB\n", "Word GARB not in wordlist but in grammar file at line 11 of "},
      {">REL\n", ">\n", "Word entry expected at line 13 of "},
      {">SENTENCE-END\n", "PoS\n>SENTENCE-END\n", "> expected at line 3 of "},
      {" PoH\n>PoS", "PoH\n>PoS", "follower PoH not indented at line 5 of "},
      {" PoS\n PoH\n>PoS", " PoS PoH\n>PoS", "one word per line expected ( PoS PoH) at line 4 of "},
      {">REL\n", ">PoS\n", "second entry for PoS at line 13 of "},
      {"/* RM", "/ RM", "/ illegal outside a /* */ comment at line 1 of "},
      {"word pairs */", "word pairs", "unterminated /* comment at line 1 of "},
  };
  t::TempDir tmp;
  t::spit(tmp / "wl", t::kWpWords);
  for (const auto& c : cases) {
    std::string text = t::kWpGrammar;
    size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    t::spit(tmp / "wp", text);
    auto r = t::run(t::tool("HBuild") + " -w " + tmp / "wp " + tmp / "wl " + tmp / "o.slf");
    EXPECT_NE(r.status, 0) << c.message;
    EXPECT_NE(r.err.find(c.message + tmp / "wp"), std::string::npos) << r.err;
    EXPECT_FALSE(file_exists(tmp / "o.slf"));
  }
}

}  // namespace
