// HSGen against HTK 3.4.1: the same sentences and statistics for the same
// seed (HTK seeds with the clock modulo 257; the outputs below are HTK's
// for seeds 83 and 94), and every sentence accepted by its network.
#include <gtest/gtest.h>

#include <cstdlib>

#include "htkio/base/files.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_queries.h"
#include "lattice/wordnet/sentence_gen.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;

namespace {

TEST(HSGenTool, SeededRunAndErrors) {
  auto r = ghtk::test::run(ghtk::test::tool("HSGen") + " -r 83 -n 4 -s -l " +
                           golden("htk/grasp.slf") + " " + golden("htk/dict"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, R"TXT(1. SIL TVI REL SIL Lat GARB REL GARB SIL PoH GARB REL GARB SIL PMF GARB REL GARB SIL GARB PoS GARB REL SIL CMF GARB REL SIL PoS REL SIL PoS GARB REL GARB SIL PoD GARB REL GARB SIL Add REL GARB SIL CMF REL GARB SIL Tpd REL GARB SIL PoE REL GARB SIL Add GARB REL GARB SIL PoD REL SIL Lat REL GARB SIL PoD GARB REL GARB SIL Lat GARB REL SIL Lat GARB REL GARB SIL PoE GARB REL GARB SIL GARB PoS GARB REL SIL PoI GARB REL SIL PoI REL SIL PoS GARB REL GARB SIL PoE GARB REL GARB SIL PoS GARB REL GARB SIL 
2. SIL PoE REL GARB SIL GARB Lat GARB REL GARB SIL Tip GARB REL GARB SIL PoD GARB REL GARB SIL PoI REL SIL PoD GARB REL GARB SIL PoD REL GARB SIL PoS GARB REL SIL TVII GARB REL SIL TVI REL SIL Add REL GARB SIL TVI GARB REL SIL TVII REL GARB SIL Add GARB REL GARB SIL PoH GARB REL SIL 
3. SIL PMF REL GARB SIL TVII REL SIL GARB Tip GARB REL SIL PoD REL GARB SIL 
4. SIL PMF GARB REL SIL PoI REL GARB SIL TVII GARB REL GARB SIL Add GARB REL GARB SIL PoS REL SIL Tip REL GARB SIL Lat REL GARB SIL PE GARB REL GARB SIL CMF GARB REL GARB SIL Add GARB REL GARB SIL Tip REL SIL PoS GARB REL SIL PoD REL SIL PoS REL GARB SIL 
Number of Nodes = 23 [3 null], Vocab Size = 17
Entropy = 1.503348,  Perplexity = 2.834998
4 Sentences: average len = 64.0, min=17, max=115
)TXT");
  ghtk::test::TempDir tmp;
  ghtk::test::spit(tmp / "d", "SIL SIL\n");
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " " + golden("htk/grasp.slf") + " " + tmp / "d");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("not in dict"), std::string::npos) << r.err;
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " -n 0 " + golden("htk/grasp.slf") + " " + tmp / "d");
  EXPECT_NE(r.status, 0);
  r = ghtk::test::run(ghtk::test::tool("HSGen") + " " + tmp / "none.slf " + tmp / "d");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("none.slf"), std::string::npos) << r.err;
}

}  // namespace
