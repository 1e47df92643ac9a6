// Network expansion (HTK's ExpandWordNet for closed-dictionary systems) on
// hand-made lattices: one model node per unit of each pronunciation, a word
// end after it, links in the lattice's order, and HTK's errors.
#include <gtest/gtest.h>

#include <map>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/network/network.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

const std::map<std::string, int> kModels = {{"a", 0}, {"b", 1}, {"c", 2}, {"t", 3}};

bool lookup(const std::string& unit, int* hmm, bool* tee) {
  auto it = kModels.find(unit);
  if (it == kModels.end()) return false;
  *hmm = it->second;
  *tee = unit == "t";
  return true;
}

// The network points into its dictionary, which must outlive it.
struct Expanded {
  Dictionary dict;
  Network net;
};
Expanded expand(const std::string& slf, const std::string& dict, const NetworkOptions& o = {}) {
  Expanded e;
  e.dict = Dictionary::parse(dict, "dict");
  e.net = expand_network(parse_slf(slf, "n.slf"), e.dict, lookup, o);
  return e;
}

const char* kOneWord = "VERSION=1.0\nN=3 L=2\nI=0 W=!NULL\nI=1 W=X\nI=2 W=!NULL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n";

int count(const Network& n, NetNode::Kind k) {
  int c = 0;
  for (const NetNode& x : n.nodes) c += x.kind == k ? 1 : 0;
  return c;
}

}  // namespace

TEST(Network, EachUnitIsAModelNodeAndEachWordEndsInAWordNode) {
  const Expanded e = expand(kOneWord, "X a b c\n");
  const Network& n = e.net;
  EXPECT_EQ(count(n, NetNode::Hmm), 3);
  ASSERT_GE(n.initial, 0);
  ASSERT_GE(n.final, 0);
  // Follow the single path from the start: a, b, c, then X's word end.
  std::vector<std::string> seen;
  int at = n.initial;
  for (int steps = 0; steps < 10 && at != n.final; ++steps) {
    const NetNode& node = n.nodes[at];
    if (node.kind == NetNode::Hmm) seen.push_back(std::to_string(node.hmm));
    else if (node.pron) seen.push_back(node.pron->word);
    ASSERT_EQ(node.num_links, 1) << at;
    at = n.links_of(node)[0].node;
  }
  EXPECT_EQ(at, n.final);
  EXPECT_EQ(seen, (std::vector<std::string>{"0", "1", "2", "X"}));
}

TEST(Network, PronunciationsAreAlternativesAndDuplicatesAreDropped) {
  const Expanded e = expand(kOneWord, "X a b\nX c\nX a b\n");
  EXPECT_EQ(count(e.net, NetNode::Hmm), 3);  // a b, c; the second "a b" dropped
  EXPECT_EQ(e.net.duplicate_prons, 1);
  NetworkOptions keep;
  keep.remove_duplicate_prons = false;
  EXPECT_EQ(count(expand(kOneWord, "X a b\nX c\nX a b\n", keep).net, NetNode::Hmm), 5);
}

TEST(Network, TeeOnlyPronunciationsAreReported) {
  const Expanded e = expand(kOneWord, "X t\n");
  ASSERT_EQ(e.net.tee_words.size(), 1u);
  EXPECT_EQ(e.net.tee_words[0].second, "X");
}

TEST(Network, MissingWordAndMissingModelAreHtksErrors) {
  EXPECT_EQ(expect_htk_error([] { expand(kOneWord, "Y a\n"); }).code(), 8251);
  EXPECT_EQ(expect_htk_error([] { expand(kOneWord, "X z\n"); }).code(), 8231);
}
