// GNet: DOT export and network/dictionary/HMM-list checks.
#include <gtest/gtest.h>

#include "lattice/wordnet/dot.h"
#include "lattice/wordnet/grammar.h"
#include "lattice/wordnet/net_check.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

TEST(Dot, DrawsWordsNullsSubLatticesAndScores) {
  Lattice lat = parse_slf(
      "SUBLAT=g\nN=2 L=1\nI=0 W=\"a\\\"b\"\nI=1 W=!NULL\nJ=0 S=0 E=1\n.\n"
      "N=3 L=2\nI=0 W=!NULL\nI=1 L=g\nI=2 W=x\nJ=0 S=0 E=1 l=-0.69\nJ=1 S=1 E=2\n",
      "t.slf");
  std::string dot = format_dot(lat, "t");
  EXPECT_EQ(dot.substr(0, 28), "digraph \"t\" {\n  rankdir=LR;\n");
  EXPECT_NE(dot.find("subgraph \"cluster_g\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"g:0\" [shape=doublecircle, label=\"a\\\"b\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"1\" [shape=box, label=\"L=g\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"0\" -> \"1\" [label=\"-0.69\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"1\" -> \"2\";"), std::string::npos) << dot;
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
}

TEST(NetCheck, ListsMissingWordsAndUnits) {
  Lattice lat = compile_grammar("( SIL < PoS | Tip > REL SIL )", "g").lattice;
  Dictionary d = Dictionary::parse("SIL sil\nPoS PoS\nREL REL\n", "d");
  std::vector<std::string> models{"PoS", "REL", "SIL"};
  NetCheck c = check_network(lat, &d, &models);
  EXPECT_EQ(c.words_missing, std::vector<std::string>{"Tip"});
  EXPECT_EQ(c.units_missing, std::vector<std::string>{"sil"});
  EXPECT_EQ(format_check(c), "word not in dictionary: Tip\nunit not in HMM list: sil\n");
  d.add(Pronunciation{"Tip", "", false, 1.0, {"Tip"}});
  models.push_back("sil");
  models.push_back("Tip");
  EXPECT_TRUE(check_network(lat, &d, &models).ok());
}

}  // namespace
