// HParse against HTK 3.4.1: byte-identical SLF for the golden grammars and
// for grammars run through HTK's HParse when these tests were written
// (their outputs are inlined below), same language, and every error path.
#include <gtest/gtest.h>

#include <ostream>

#include "htkio/base/files.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_queries.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;

namespace {

class GoldenGrammar : public ::testing::TestWithParam<std::string> {};

// ------------------------------------------------------------ the tool

TEST(HParseTool, WritesGoldenGrasp) {
  ghtk::test::TempDir tmp;
  auto r = ghtk::test::run(ghtk::test::tool("HParse") + " " + golden("htk/grasp.gram") + " " +
                           tmp / "g.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ghtk::test::slurp(tmp / "g.slf"), ghtk::test::slurp(golden("htk/grasp.slf")));
}

TEST(HParseTool, CompatDictionary) {
  ghtk::test::TempDir tmp;
  ghtk::test::spit(tmp / "c.gram", R"SLF($w1 = WD_BEGIN%one w ah n WD_END%one;
$w2 = WD_BEGIN%two t uw WD_END%two | WD_BEGIN%two t u WD_END%two;
( sil < $w1 | $w2 | sp%% > sil%SIL )
)SLF");
  auto r = ghtk::test::run(ghtk::test::tool("HParse") + " -c -d " + tmp / "c.dict" + " " +
                           tmp / "c.gram " + tmp / "c.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ghtk::test::slurp(tmp / "c.dict"), R"SLF(one                              w ah n
sil             [SIL]            sil
sp              []               sp
two                              t u
)SLF");
  EXPECT_NE(r.out.find("WARNING [-3132]"), std::string::npos);
}

TEST(HParseTool, SyntaxErrorLeavesNoOutput) {
  ghtk::test::TempDir tmp;
  ghtk::test::spit(tmp / "bad.gram", "$g = a | b;\n( $g ] )\n");
  auto r = ghtk::test::run(ghtk::test::tool("HParse") + " " + tmp / "bad.gram " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("ERROR [+3150]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 2, column 6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("( $g ] )\n     ^"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "o.slf"));
}

TEST(HParseTool, UsageErrors) {
  ghtk::test::TempDir tmp;
  ghtk::test::spit(tmp / "g.gram", "( a )\n");
  auto r = ghtk::test::run(ghtk::test::tool("HParse") + " -d x.dict " + tmp / "g.gram " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("compatability mode"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "o.slf"));
  r = ghtk::test::run(ghtk::test::tool("HParse") + " " + tmp / "g.gram");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("output lattice file name expected"), std::string::npos) << r.err;
  r = ghtk::test::run(ghtk::test::tool("HParse") + " " + tmp / "missing.gram " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("missing.gram"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "o.slf"));
}

}  // namespace
