// HBuild -n (back-off bigram -> word network) against HTK 3.4.1: the
// expected networks below are HTK 3.4.1 HBuild's output for the same input.
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "lattice/wordnet/bigram_net.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

const char* kLm = R"TXT(\data\
ngram 1=5
ngram 2=6

\1-grams:
-99.0 !ENTER -0.30103
-0.5 one -0.2
-0.6 two
-0.7 three -0.1
-0.4 !EXIT

\2-grams:
-0.3 !ENTER one
-0.4 !ENTER two
-0.2 one three
-0.1 one !EXIT
-0.25 three two
-0.15 three !EXIT

\end\
)TXT";

// HTK 3.4.1: HBuild -n lm wl out (wl: !ENTER !EXIT one three two).
const char* kHtkNet = R"TXT(VERSION=1.0
N=6    L=14   
I=0    W=!NULL               
I=1    W=!ENTER              
I=2    W=one                 
I=3    W=two                 
I=4    W=three               
I=5    W=!EXIT               
J=0     S=1    E=0    l=-0.69    
J=1     S=2    E=0    l=-0.46    
J=2     S=3    E=0    l=0.00     
J=3     S=4    E=0    l=-0.23    
J=4     S=0    E=2    l=-1.15    
J=5     S=1    E=2    l=-0.69    
J=6     S=0    E=3    l=-1.38    
J=7     S=1    E=3    l=-0.92    
J=8     S=4    E=3    l=-0.58    
J=9     S=0    E=4    l=-1.61    
J=10    S=2    E=4    l=-0.46    
J=11    S=0    E=5    l=-0.92    
J=12    S=2    E=5    l=-0.23    
J=13    S=4    E=5    l=-0.35    
)TXT";

TEST(HBuildBigram, BackoffNetworkAsHTK) {
  SlfWriteOptions w;
  w.lm = true;
  Lattice lat = build_backoff_bigram(parse_arpa_bigram(kLm, "lm"),
                                     Dictionary::parse("!ENTER\n!EXIT\none\nthree\ntwo\n", "wl"));
  EXPECT_EQ(format_slf(lat, w), kHtkNet);
}

TEST(HBuildBigram, ReadsScoresAsNaturalLogFloats) {
  BackoffBigram lm = parse_arpa_bigram(kLm, "lm");
  ASSERT_EQ(lm.words.size(), 5u);
  EXPECT_EQ(lm.words[3], "three");
  EXPECT_FLOAT_EQ(lm.unigram[3], -0.7f * 2.302585093f);
  EXPECT_FALSE(lm.backoff[2]);
  ASSERT_EQ(lm.successors[0].size(), 2u);
  EXPECT_EQ(lm.successors[0][0].first, 1);
  EXPECT_EQ(lm.successors[0][1].first, 2);
}

TEST(HBuildBigram, StartAndEndWordsRequired) {
  BackoffBigram lm = parse_arpa_bigram(kLm, "lm");
  Dictionary wl = Dictionary::parse("!ENTER\n!EXIT\none\nthree\ntwo\n", "wl");
  BigramNetOptions o;
  o.enter = "<s>";
  EXPECT_THROW(build_backoff_bigram(lm, wl, o), HtkError);
  o = {};
  o.exit = "</s>";
  EXPECT_THROW(build_backoff_bigram(lm, wl, o), HtkError);
}

}  // namespace
