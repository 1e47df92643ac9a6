// The N-best search over a word lattice (HTK's TranscriptionFromLattice):
// order by total score, distinct word sequences only, LM scale and word
// penalty applied as HTK does, and no route an error.
#include <gtest/gtest.h>

#include "lattice/decoder/word_lattice.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {

// start(0) -> a|b|a' -> !NULL -> end(1); a and a' are two nodes of word a.
struct Fixture {
  Pronunciation a{"a", "", false, 1.0, {"A"}}, b{"b", "", false, 1.0, {"B"}};
  WordLattice lat;
  Fixture() {
    lat.nodes.resize(6);
    lat.nodes[0].has_word = lat.nodes[1].has_word = false;
    lat.nodes[2].pron = &a;
    lat.nodes[3].pron = &b;
    lat.nodes[4].pron = &a;
    // node 5: !NULL
    auto arc = [&](int s, int e, float ac, float lm) {
      LatticeArc x;
      x.start = s;
      x.end = e;
      x.aclike = ac;
      x.lmlike = lm;
      lat.arcs.push_back(x);
    };
    arc(0, 2, -10, -1);  // a:  -11
    arc(0, 3, -12, -1);  // b:  -13
    arc(0, 4, -11, 0);   // a': -11, same words as a
    arc(2, 5, -1, 0);
    arc(3, 5, -1, 0);
    arc(4, 5, -1, 0);
    arc(5, 1, 0, 0);
  }
};

std::vector<std::string> words(const WordLattice& lat, const std::vector<int>& path) {
  std::vector<std::string> w;
  for (int a : path) {
    const LatticeNode& n = lat.nodes[lat.arcs[a].end];
    w.push_back(!n.has_word ? "<end>" : n.pron ? n.pron->word : "!NULL");
  }
  return w;
}

using Words = std::vector<std::string>;

}  // namespace

TEST(NBest, BestFirstDistinctWordSequences) {
  Fixture f;
  auto paths = best_paths(f.lat, 5);
  ASSERT_EQ(paths.size(), 2u);  // a' repeats the words of a
  EXPECT_EQ(words(f.lat, paths[0]), (Words{"a", "!NULL", "<end>"}));
  EXPECT_EQ(words(f.lat, paths[1]), (Words{"b", "!NULL", "<end>"}));
  // Equal scores (a and a'): HTK queues a node's arcs newest first and a
  // later entry goes before equal ones, so the oldest arc, a, wins.
  EXPECT_EQ(paths[0][0], 0);
  EXPECT_EQ(best_paths(f.lat, 1).size(), 1u);
}

TEST(NBest, ScaledLmAndPenaltyDecide) {
  Fixture f;
  // LM scale 3: a costs -13, a' -11; penalty only on real words.
  f.lat.lm_scale = 3;
  f.lat.word_pen = -100;
  EXPECT_DOUBLE_EQ(f.lat.total_like(f.lat.arcs[0]), -113.0);
  EXPECT_DOUBLE_EQ(f.lat.total_like(f.lat.arcs[3]), -1.0);
  f.lat.arcs[1].aclike = -5;  // b: -5 - 3 = -8 beats a' (-11)
  auto paths = best_paths(f.lat, 2);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(words(f.lat, paths[0])[0], "b");
  EXPECT_EQ(paths[1][0], 2);
}

TEST(NBest, NoRouteIsAnError) {
  Fixture f;
  f.lat.arcs.clear();  // the only route scores below LSMALL
  f.lat.arcs.push_back(LatticeArc{0, 1, -1e10f, 0, 0, {}});
  HtkError e = test::expect_htk_error([&] { best_paths(f.lat, 1); });
  EXPECT_EQ(e.code(), 8522);
}
