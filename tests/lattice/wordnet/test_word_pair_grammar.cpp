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

TEST(HBuildWordPair, NetworkAsHTK) {
  SlfWriteOptions w;
  w.lm = true;
  Dictionary wl = Dictionary::parse(kWords, "wl");
  EXPECT_EQ(format_slf(build_word_pair(parse_word_pair(kGrammar, "wp", wl)), w), kHtkNet);
}

TEST(HBuildWordPair, GrammarsHTKCannotBuildAreRefused) {
  Dictionary wl = Dictionary::parse(kWords, "wl");
  // No sentence starts.
  EXPECT_THROW(build_word_pair(parse_word_pair("/**/\n>PoS\n SENTENCE-END\n", "wp", wl)), HtkError);
  // A follower without an entry of its own.
  EXPECT_THROW(build_word_pair(parse_word_pair("/**/\n>SENTENCE-END\n PoS\n>PoS\n REL\n", "wp", wl)), HtkError);
  EXPECT_THROW(parse_word_pair("  \n", "wp", wl), HtkError);
}

}  // namespace
