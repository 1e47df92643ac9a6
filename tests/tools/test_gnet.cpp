// GNet: DOT export and network/dictionary/HMM-list checks.
#include <gtest/gtest.h>

#include "lattice/wordnet/dot.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_check.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

TEST(GNetTool, GraspFilesAreConsistent) {
  auto r = t::run(t::tool("GNet") + " check -d " + t::source("grammars/grasp.dict") + " -h " +
                  t::source("grammars/grasp.hmmlist") + " " + t::source("grammars/grasp.gram"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "network, dictionary and HMM list are consistent\n");
}

TEST(GNetTool, GraspGrammarCompilesToTheGoldenNetwork) {
  t::TempDir tmp;
  auto r = t::run(t::tool("HParse") + " " + t::source("grammars/grasp.gram") + " " + tmp / "g.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(t::slurp(tmp / "g.slf"), t::slurp(t::golden("htk/grasp.slf")));
}

TEST(GNetTool, CheckFailsOnMissingEntriesAndDotWorksOnSlf) {
  t::TempDir tmp;
  t::spit(tmp / "d", "SIL SIL\nREL REL\n");
  auto r = t::run(t::tool("GNet") + " check -d " + tmp / "d " + t::golden("htk/grasp.slf"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("word not in dictionary: PoS\n"), std::string::npos) << r.out;
  r = t::run(t::tool("GNet") + " dot " + t::golden("htk/grasp.slf"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("label=\"PoS\""), std::string::npos);
}

TEST(GNetTool, Errors) {
  t::TempDir tmp;
  t::spit(tmp / "bad.gram", "( a | )\n");
  auto r = t::run(t::tool("GNet") + " dot " + tmp / "bad.gram");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Factor expected"), std::string::npos) << r.err;
  r = t::run(t::tool("GNet") + " frob " + t::golden("htk/grasp.slf"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("unknown command"), std::string::npos) << r.err;
  r = t::run(t::tool("GNet") + " check " + t::golden("htk/grasp.slf"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("-d"), std::string::npos) << r.err;
}

}  // namespace
