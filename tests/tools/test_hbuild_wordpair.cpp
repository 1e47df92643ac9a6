// HBuild -w (word-pair grammar -> word network) against HTK 3.4.1: the
// expected networks below are HTK 3.4.1 HBuild's output for the same input.
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "lattice/wordnet/word_pair_grammar.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

const char* kGrammar = R"TXT(/* RM style
  word pairs */
>SENTENCE-END
 PoS
 PoH
>PoS
 PoH
 SENTENCE-END
>PoH
 PoS
 REL
 SENTENCE-END
>REL
 SENTENCE-END
)TXT";

// HTK 3.4.1: HBuild -w wp wl out (wl: PoS PoH REL).
const char* kHtkNet = R"TXT(VERSION=1.0
N=5    L=8    
I=0    W=!NULL               
I=1    W=REL                 
I=2    W=PoH                 
I=3    W=PoS                 
I=4    W=!NULL               
J=0     S=2    E=1    l=-1.10    
J=1     S=0    E=2    l=-0.69    
J=2     S=3    E=2    l=-0.69    
J=3     S=0    E=3    l=-0.69    
J=4     S=2    E=3    l=-1.10    
J=5     S=1    E=4    l=0.00     
J=6     S=2    E=4    l=-1.10    
J=7     S=3    E=4    l=-0.69    
)TXT";

const char* kWords = "PoS\nPoH\nREL\n";

TEST(HBuildWordPairTool, BracketedAsHTK) {
  t::TempDir tmp;
  t::spit(tmp / "wp", kGrammar);
  t::spit(tmp / "wl", kWords);
  auto r = t::run(t::tool("HBuild") + " -T 1 -t SIL SIL -w " + tmp / "wp " + tmp / "wl " + tmp / "o.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  // HTK 3.4.1 with -t SIL SIL: the start and end nodes become SIL.
  std::string expected = kHtkNet;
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
  t::spit(tmp / "wl", kWords);
  for (const auto& c : cases) {
    std::string text = kGrammar;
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
