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

// Start/end words given by -s, an unknown word dropped by -z -u, a bigram
// into the start word (dropped) and words without back-off weights.
const char* kUnkLm = R"TXT(\data\
ngram 1=5
ngram 2=5

\1-grams:
-1.0 <s> -0.5
-0.8 <unk> -0.1
-0.6 a
-0.7 b -0.25
-0.9 </s>

\2-grams:
-0.3 <s> a
-0.2 <s> <unk>
-0.4 <unk> b
-0.05 b </s>
-0.5 b <s>

\end\
)TXT";

// HTK 3.4.1: HBuild -n lm -s '<s>' '</s>' -z -u '<unk>' wl out (wl: a b <s> </s>).
const char* kHtkUnkNet = R"TXT(VERSION=1.0
N=5    L=8    
I=0    W=!NULL               
I=1    W=<s>                 
I=2    W=a                   
I=3    W=b                   
I=4    W=</s>                
J=0     S=1    E=0    l=-1.15    
J=1     S=2    E=0    l=0.00     
J=2     S=3    E=0    l=-0.58    
J=3     S=0    E=2    l=-1.38    
J=4     S=1    E=2    l=-0.69    
J=5     S=0    E=3    l=-1.61    
J=6     S=0    E=4    l=-2.07    
J=7     S=3    E=4    l=-0.12    
)TXT";

TEST(HBuildBigramTool, StartEndAndUnknownAsHTK) {
  t::TempDir tmp;
  t::spit(tmp / "lm", kUnkLm);
  t::spit(tmp / "wl", "a\nb\n<s>\n</s>\n");
  auto r = t::run(t::tool("HBuild") + " -T 1 -n " + tmp / "lm" + " -s '<s>' '</s>' -z -u '<unk>' " +
                  tmp / "wl " + tmp / "o.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(t::slurp(tmp / "o.slf"), kHtkUnkNet);
  EXPECT_NE(r.out.find("Converting back-off bigram -> lattice"), std::string::npos) << r.out;
  // Without -z the unknown word must be in the word list.
  r = t::run(t::tool("HBuild") + " -n " + tmp / "lm" + " -s '<s>' '</s>' " + tmp / "wl " + tmp / "p.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Word <unk> in LM not in WordList"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "p.slf"));
}

// Each malformed file: nonzero exit, message naming the file (and line),
// no output file.
TEST(HBuildBigramTool, MalformedLmErrors) {
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"-0.6 a\n", "-0.6x a\n", "Float expected for 1-gram (-0.6x a) at line 8 of "},
      {"\\end\\\n", "", "EOF searching for \\end\\ in "},
      {"-0.4 <unk> b", "-0.4 <unk> c", "Unseen word (c) in 2Gram at line 15 of "},
      {"-0.3 <s> a", "-0.3 a <s>", "Backoff weight not seen for 1th 2Gram at line 13 of "},
      {"-0.05 b </s>\n", "-0.05 b </s>\n-0.4 <unk> a\n", "2Grams out of order at line 17 of "},
      {"-0.7 b -0.25", "-0.7 a -0.25", "Duplicate word (a) in 1-gram list at line 9 of "},
      {"ngram 2=5\n", "ngram 2=5\nngram 3=1\n", "Not BiGram LM: Order = 3 in "},
      {"\\data\\", "data", "not a back-off bigram: "},
      {"-0.3 <s> a", "-0.3 <s> a -1 2", "extra text after n-gram"},
  };
  t::TempDir tmp;
  t::spit(tmp / "wl", "a\nb\n<s>\n</s>\n");
  for (const auto& c : cases) {
    std::string text = kUnkLm;
    size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    t::spit(tmp / "lm", text);
    auto r = t::run(t::tool("HBuild") + " -n " + tmp / "lm" + " -s '<s>' '</s>' -z -u '<unk>' " +
                    tmp / "wl " + tmp / "o.slf");
    EXPECT_NE(r.status, 0) << c.message;
    EXPECT_NE(r.err.find(c.message + (c.message.back() == ' ' ? tmp / "lm" : "")), std::string::npos)
        << r.err;
    EXPECT_FALSE(file_exists(tmp / "o.slf"));
  }
}

}  // namespace

// A file that ends at "\data\", and counts far beyond what the file holds:
// HTK's 8150 errors, found without allocating by the counts (the run has a
// 300 MB address-space limit; "ngram 1=100000000" once took 2.3 GB).
TEST(HBuildBigramTool, TruncatedAndOversizedCountsAreFormatErrors) {
  t::TempDir tmp;
  t::spit(tmp / "wl", "a\nb\n<s>\n</s>\n");
  const std::pair<const char*, const char*> cases[] = {
      {"\\data\\\n", "ReadBoNGram: 1Gram count missing (\\data\\) at line 1 of "},
      {"\\data\\\nngram 1=100000000\n\n\\1-grams:\n-1 a\n\\end\\\n",
       "ReadNGrams: Float expected for 1-gram (\\end\\) at line 6 of "},
  };
  for (const auto& [lm, message] : cases) {
    t::spit(tmp / "lm", lm);
    auto r = t::run(t::memory_limit() + t::tool("HBuild") + " -n " + tmp / "lm" +
                    " -s '<s>' '</s>' " + tmp / "wl " + tmp / "o.slf");
    EXPECT_EQ(r.status, 8150 % 256) << r.err;
    EXPECT_NE(r.err.find(std::string("ERROR [+8150]  ") + message + tmp / "lm"), std::string::npos)
        << r.err;
    EXPECT_FALSE(file_exists(tmp / "o.slf"));
  }
}
