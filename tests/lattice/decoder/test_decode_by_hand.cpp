// The decoder on networks small enough to score by hand: one-state models
// of one-dimensional Gaussians, frames far from all but one model, so the
// best path, its word boundaries and its log likelihood (emission logs
// plus transition logs) are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/decoder/decoder.h"
#include "lattice/network/network.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

struct HandNet {
  std::unique_ptr<TinySet> set;
  std::unique_ptr<DecoderModels> models;
  Dictionary dict;
  Network net;
  HandNet(const std::string& slf, float self_loop) {
    set = tiny_set({lr_model_text("A", {0.0f}, 1.0f, self_loop),
                    lr_model_text("B", {10.0f}, 1.0f, self_loop)},
                   {"A", "B"});
    models = std::make_unique<DecoderModels>(set->hs);
    dict = Dictionary::parse("A A\nB B\n", "dict");
    const DecoderModels* m = models.get();
    net = expand_network(parse_slf(slf, "net.slf"), dict, [m](const std::string& u, int* h, bool* tee) {
      *h = m->find(u);
      *tee = *h >= 0 && m->hmm(*h).tee;
      return *h >= 0;
    });
  }
  DecodeResult decode(const std::vector<float>& x) {
    Decoder dec(net, *models, DecoderOptions{});
    dec.start();
    for (float v : x) dec.process(&v);
    return dec.finish(false);
  }
};

// !NULL -> A -> B -> !NULL
const char* kSequence =
    "VERSION=1.0\nN=4 L=3\nI=0 W=!NULL\nI=1 W=A\nI=2 W=B\nI=3 W=!NULL\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n"
    "J=2 S=2 E=3\n";
// !NULL -> loop of (A | B) -> !NULL
const char* kLoop =
    "VERSION=1.0\nN=6 L=7\nI=0 W=!NULL\nI=1 W=!NULL\nI=2 W=A\nI=3 W=B\nI=4 W=!NULL\nI=5 W=!NULL\n"
    "J=0 S=0 E=1\nJ=1 S=1 E=2\nJ=2 S=1 E=3\nJ=3 S=2 E=4\nJ=4 S=3 E=4\nJ=5 S=4 E=1\nJ=6 S=4 E=5\n";

// A one-state model's log likelihood of frames x: entry, each emission,
// a self-loop for every frame but the last, then the exit.
double one_state_score(const std::vector<float>& x, double mean, double self_loop) {
  double s = 0;
  for (float v : x) s += log_gauss(v, mean, 1.0);
  return s + std::log(self_loop) * (x.size() - 1) + std::log(1.0 - self_loop);
}

}  // namespace

TEST(DecodeByHand, SequenceBoundaryAndScore) {
  HandNet h(kSequence, 0.5f);
  const std::vector<float> a = {0.2f, -0.1f, 0.3f}, b = {9.9f, 10.2f};
  std::vector<float> x = a;
  x.insert(x.end(), b.begin(), b.end());
  DecodeResult r = h.decode(x);
  ASSERT_TRUE(r.survived);
  EXPECT_EQ(r.frames, 5);
  std::vector<const WordArc*> words;
  for (const WordArc& w : r.arcs)
    if (w.pron) words.push_back(&w);
  ASSERT_EQ(words.size(), 2u);
  EXPECT_EQ(words[0]->pron->word, "A");
  EXPECT_EQ(words[0]->start_frame, 0);
  EXPECT_EQ(words[0]->end_frame, 3);
  EXPECT_EQ(words[1]->pron->word, "B");
  EXPECT_EQ(words[1]->end_frame, 5);
  EXPECT_NEAR(words[0]->aclike, one_state_score(a, 0.0, 0.5), 1e-3);
  EXPECT_NEAR(words[1]->aclike, one_state_score(b, 10.0, 0.5), 1e-3);
}

TEST(DecodeByHand, LoopPicksTheModelNearestEachRun) {
  // Leaving a word and entering it again (0.1) costs more than staying (0.9).
  HandNet h(kLoop, 0.9f);
  const std::vector<float> x = {10.1f, 9.7f, 0.1f, 0.2f, -0.4f, 10.3f};
  DecodeResult r = h.decode(x);
  ASSERT_TRUE(r.survived);
  std::string seq;
  double total = 0;
  for (const WordArc& w : r.arcs)
    if (w.pron) seq += w.pron->word, total += w.aclike;
  EXPECT_EQ(seq, "BAB");
  const double expected = one_state_score({10.1f, 9.7f}, 10.0, 0.9) +
                          one_state_score({0.1f, 0.2f, -0.4f}, 0.0, 0.9) +
                          one_state_score({10.3f}, 10.0, 0.9);
  EXPECT_NEAR(total, expected, 1e-3);
}

TEST(DecodeByHand, TooFewFramesForThePathSurviveNothing) {
  HandNet h(kSequence, 0.5f);
  DecodeResult r = h.decode({0.0f});  // A and B need a frame each
  EXPECT_FALSE(r.survived);
}
