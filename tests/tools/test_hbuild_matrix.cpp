// HBuild -m (matrix bigram -> word network) against HTK 3.4.1: the expected
// network below is HTK 3.4.1 HBuild's output for the same input.
#include <gtest/gtest.h>

#include "htkio/base/files.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

// Repeats (p*k), a zero entry (LZERO link) and the start->end pair (no link).
const char* kMatrix = R"TXT(!ENTER 0 0.5 0.5 0
a 0 0.2*2 0.6
b 0 0.5 0 0.5
!EXIT 0.25*4
)TXT";

// HTK 3.4.1: HBuild -m bg wl out (wl: !ENTER !EXIT a b).
const char* kHtkNet = R"TXT(VERSION=1.0
N=4    L=8    
I=0    W=!ENTER              
I=1    W=a                   
I=2    W=b                   
I=3    W=!EXIT               
J=0     S=0    E=1    l=-0.69    
J=1     S=1    E=1    l=-1.61    
J=2     S=2    E=1    l=-0.69    
J=3     S=0    E=2    l=-0.69    
J=4     S=1    E=2    l=-1.61    
J=5     S=2    E=2    l=-10000000000.00 
J=6     S=1    E=3    l=-0.51    
J=7     S=2    E=3    l=-0.69    
)TXT";

struct Fixture {
  t::TempDir tmp;
  Fixture() { t::spit(tmp / "wl", "!ENTER\n!EXIT\na\nb\n"); }
  // Under a 300 MB address-space limit: sizes must come from the data.
  t::RunResult run(const std::string& bg, const std::string& opts = "") {
    t::spit(tmp / "bg", bg);
    return t::run(t::memory_limit() + t::tool("HBuild") + " " + opts + " -m " + tmp / "bg " +
                  tmp / "wl " + tmp / "o.slf");
  }
};

TEST(HBuildMatrixTool, NetworkAsHTK) {
  Fixture f;
  auto r = f.run(kMatrix, "-T 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(t::slurp(f.tmp / "o.slf"), kHtkNet);
  EXPECT_NE(r.out.find("Converting matrix bigram -> lattice"), std::string::npos) << r.out;
}

TEST(HBuildMatrixTool, UnknownWordZapped) {
  Fixture f;
  auto r = f.run("!ENTER 0 0.5 0.25 0.25 0\na 0 0.2*2 0.3 0.3\n<unk> 0 1 0 0 0\nb 0 0.5 0 0 0.5\n!EXIT 0.2*5\n",
                 "-z -u '<unk>'");
  ASSERT_EQ(r.status, 0) << r.err;
  // Same words and links as without <unk>; the probabilities are the rows'.
  std::string out = t::slurp(f.tmp / "o.slf");
  EXPECT_NE(out.find("N=4    L=8"), std::string::npos) << out;
  EXPECT_EQ(out.find("<unk>"), std::string::npos) << out;
}

TEST(HBuildMatrixTool, RowNotSummingToOneWarns) {
  Fixture f;
  auto r = f.run("!ENTER 0 0.5 0.6 0\na 0 0.2*2 0.6\nb 0 0.5 0 0.5\n!EXIT 0.25*4\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("WARNING [-8151]  ReadMatBigram: Row 1 of bigram " + f.tmp / "bg adds up to 1.100000"),
            std::string::npos)
      << r.out;
}

// Each malformed file: nonzero exit, message naming the file (and line), no
// output file.
TEST(HBuildMatrixTool, MalformedErrors) {
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"a 0 0.2*2", "a 0 -0.2*2", "entry 2 for a is -ve (-2.000000e-01) at line 2 of "},
      {"b 0 0.5 0 0.5", "b 0 0.5 0.5", "Wrong number of items in row 3 at line 3 of "},
      {"!EXIT 0.25*4\n", "!EXIT 0.25*4\nc 0.25*4\n", "More rows than columns in bigram at line 5 of "},
      {"!EXIT 0.25*4\n", "", "More columns than rows in bigram "},
      {"b 0 0.5", "a 0 0.5", "Duplicated name a in bigram at line 3 of "},
      {"a 0 0.2*2", "a 0 0.2*x", "Int expected after * (0.2*x) at line 2 of "},
      {"a 0 0.2*2", "a 0 0.2y*2", "Float expected (0.2y*2) at line 2 of "},
      {"!ENTER 0 0.5 0.5 0\n", "\\data\\\n!ENTER 0 0.5 0.5 0\n", "not a matrix bigram: "},
      {"!ENTER 0 0.5 0.5 0", "!ENTER", "First row invalid (0 entries) at line 1 of "},
      // Repeats beyond any row's length are not expanded (this one took 8 GB).
      {"a 0 0.2*2", "a 0 0.2*2147483648", "Wrong number of items in row 2 at line 2 of "},
      {"!ENTER 0 0.5 0.5 0", "!ENTER 0.5*2147483648", "More columns than rows in bigram "},
  };
  for (const auto& c : cases) {
    Fixture f;
    std::string text = kMatrix;
    size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    auto r = f.run(text);
    EXPECT_NE(r.status, 0) << c.message;
    EXPECT_NE(r.err.find(c.message + f.tmp / "bg"), std::string::npos) << r.err;
    EXPECT_FALSE(file_exists(f.tmp / "o.slf"));
  }
}

TEST(HBuildMatrixTool, StartEndAndWordListChecked) {
  Fixture f;
  auto r = f.run(kMatrix, "-s a !EXIT");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("does not contain ENTER symbol a"), std::string::npos) << r.err;
  r = f.run(kMatrix, "-s !ENTER b");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("does not contain EXIT symbol b"), std::string::npos) << r.err;
  t::spit(f.tmp / "wl", "!ENTER\n!EXIT\na\n");
  r = f.run(kMatrix);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Word b in LM not in WordList"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(f.tmp / "o.slf"));
}

}  // namespace
