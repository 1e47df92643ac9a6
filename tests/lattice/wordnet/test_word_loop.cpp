// HBuild against HTK 3.4.1 (outputs inlined below). HTK orders the words
// of a loop by its hash table, which depends on memory addresses; the
// inlined run had them in word-list order, the order we always use.
#include <gtest/gtest.h>

#include "htkio/base/files.h"
#include "lattice/wordnet/net_queries.h"
#include "lattice/wordnet/word_loop.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

const char* kWords = "PoS\nPoH\nREL\nSIL\nGARB\nTip\n";

TEST(HBuild, WordLoopAsHTK) {
  SlfWriteOptions w;
  w.lm = true;
  EXPECT_EQ(format_slf(build_word_loop(Dictionary::parse(kWords, "wl")), w), R"TXT(VERSION=1.0
N=10   L=15   
I=0    W=!NULL               
I=1    W=!NULL               
I=2    W=PoS                 
I=3    W=PoH                 
I=4    W=REL                 
I=5    W=SIL                 
I=6    W=GARB                
I=7    W=Tip                 
I=8    W=!NULL               
I=9    W=!NULL               
J=0     S=0    E=1    l=0.00     
J=1     S=8    E=1    l=0.00     
J=2     S=1    E=2    l=-1.79    
J=3     S=1    E=3    l=-1.79    
J=4     S=1    E=4    l=-1.79    
J=5     S=1    E=5    l=-1.79    
J=6     S=1    E=6    l=-1.79    
J=7     S=1    E=7    l=-1.79    
J=8     S=2    E=8    l=0.00     
J=9     S=3    E=8    l=0.00     
J=10    S=4    E=8    l=0.00     
J=11    S=5    E=8    l=0.00     
J=12    S=6    E=8    l=0.00     
J=13    S=7    E=8    l=0.00     
J=14    S=8    E=9    l=0.00     
)TXT");
}

TEST(HBuild, BracketedLoopLanguage) {
  Lattice lat = build_word_loop(Dictionary::parse(kWords, "wl"), std::make_pair("SIL", "SIL"));
  EXPECT_TRUE(accepts(lat, {"SIL", "PoS", "SIL"}));
  EXPECT_TRUE(accepts(lat, {"SIL", "PoS", "REL", "Tip", "SIL"}));
  EXPECT_FALSE(accepts(lat, {"SIL", "SIL"}));
  EXPECT_FALSE(accepts(lat, {"PoS"}));
}

}  // namespace
