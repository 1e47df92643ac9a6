// The single-model trainers' engines (HInit's segmental k-means, HRest's
// Baum-Welch) in process, on segments whose estimates are known in closed
// form: one emitting state takes every frame, and well separated states
// split the frames exactly, so means and variances are sample moments and
// the self-loop probability is (frames - segments) / frames.
#include <gtest/gtest.h>

#include "hmmdefs/train/segment_baum_welch.h"
#include "hmmdefs/train/segment_store.h"
#include "hmmdefs/train/segmental_kmeans.h"
#include "htkio/base/report.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

SegmentStore store_of(const std::vector<std::vector<float>>& segments) {
  SegmentStore s(1);
  for (const auto& seg : segments) s.add(seg.data(), static_cast<int>(seg.size()));
  return s;
}

struct Moments {
  double mean = 0, var = 0;
};
Moments moments(const std::vector<std::vector<float>>& segments) {
  Moments m;
  int n = 0;
  for (const auto& s : segments)
    for (float v : s) m.mean += v, ++n;
  m.mean /= n;
  for (const auto& s : segments)
    for (float v : s) m.var += (v - m.mean) * (v - m.mean);
  m.var /= n;
  return m;
}

const MixPdf& gaussian(const HmmDef& h, int state) { return *h.state(state).streams[0].mix[0].pdf; }

// Runs one of the trainers on model A of a fresh set and checks the one-state closed form.
template <class Train>
void expect_one_state_closed_form(Train train) {
  const std::vector<std::vector<float>> segs = {{1.0f, 2.0f, 3.5f}, {0.5f, 2.5f}, {1.5f, 1.0f, 3.0f, 2.0f}};
  auto set = tiny_set({lr_model_text("A", {0.0f}, 1.0f, 0.5f)}, {"A"});
  HmmDef& a = *set->hs.find_physical("A");
  train(set->hs, a, store_of(segs));
  const Moments m = moments(segs);
  EXPECT_NEAR(gaussian(a, 1).mean->v[0], m.mean, 1e-5);
  EXPECT_NEAR(gaussian(a, 1).var->v[0], m.var, 1e-5);
  EXPECT_NEAR(a.trans->prob(1, 1), (9.0 - 3.0) / 9.0, 1e-5);
  EXPECT_NEAR(a.trans->prob(1, 2), 3.0 / 9.0, 1e-5);
}

template <class Train>
void expect_separated_states(Train train) {
  const std::vector<std::vector<float>> segs = {{0.1f, -0.3f, 9.8f, 10.4f, 10.0f},
                                                {0.2f, 0.0f, 0.3f, 9.6f}};
  auto set = tiny_set({lr_model_text("A", {0.0f, 10.0f}, 1.0f, 0.5f)}, {"A"});
  HmmDef& a = *set->hs.find_physical("A");
  train(set->hs, a, store_of(segs));
  const Moments low = moments({{0.1f, -0.3f, 0.2f, 0.0f, 0.3f}});
  const Moments high = moments({{9.8f, 10.4f, 10.0f, 9.6f}});
  EXPECT_NEAR(gaussian(a, 1).mean->v[0], low.mean, 1e-5);
  EXPECT_NEAR(gaussian(a, 2).mean->v[0], high.mean, 1e-5);
  EXPECT_NEAR(gaussian(a, 1).var->v[0], low.var, 1e-5);
  EXPECT_NEAR(gaussian(a, 2).var->v[0], high.var, 1e-5);
  EXPECT_NEAR(a.trans->prob(1, 1), 3.0 / 5.0, 1e-5);  // 5 frames, 2 leave
  EXPECT_NEAR(a.trans->prob(2, 2), 2.0 / 4.0, 1e-5);
}

}  // namespace

TEST(SegmentalKMeans, OneStateTakesTheSampleMoments) {
  expect_one_state_closed_form([](HmmSet& hs, HmmDef& h, const SegmentStore& s) {
    Reporter quiet("HInit", static_cast<std::FILE*>(nullptr), 0);
    segmental_kmeans(hs, h, s, SegmentalKMeansOptions{}, quiet);
  });
}

TEST(SegmentalKMeans, ViterbiMovesTheUniformSplitToTheData) {
  expect_separated_states([](HmmSet& hs, HmmDef& h, const SegmentStore& s) {
    Reporter quiet("HInit", static_cast<std::FILE*>(nullptr), 0);
    SegmentalKMeansOptions o;
    o.min_var = 1e-4f;
    segmental_kmeans(hs, h, s, o, quiet);
  });
}

TEST(SegmentBaumWelch, OneStateTakesTheSampleMoments) {
  expect_one_state_closed_form([](HmmSet& hs, HmmDef& h, const SegmentStore& s) {
    Reporter quiet("HRest", static_cast<std::FILE*>(nullptr), 0);
    segment_baum_welch(hs, h, s, SegmentBaumWelchOptions{}, quiet);
  });
}

TEST(SegmentBaumWelch, SeparatedStatesSplitTheFrames) {
  expect_separated_states([](HmmSet& hs, HmmDef& h, const SegmentStore& s) {
    Reporter quiet("HRest", static_cast<std::FILE*>(nullptr), 0);
    segment_baum_welch(hs, h, s, SegmentBaumWelchOptions{}, quiet);
  });
}

TEST(SegmentalKMeans, SegmentShorterThanTheStatesIsHtkError2122) {
  auto set = tiny_set({lr_model_text("A", {0.0f, 1.0f, 2.0f}, 1.0f, 0.5f)}, {"A"});
  Reporter quiet("HInit", static_cast<std::FILE*>(nullptr), 0);
  const SegmentStore s = store_of({{0.0f, 1.0f}});
  EXPECT_EQ(expect_htk_error([&] {
              segmental_kmeans(set->hs, *set->hs.find_physical("A"), s, SegmentalKMeansOptions{}, quiet);
            }).code(),
            2122);
}
