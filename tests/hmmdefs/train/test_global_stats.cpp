// HCompV's statistics in process: the global mean and variance of known
// frames (single precision, as HTK), the variance floor macros' text, and
// the per-speaker cepstral normalisation files.
#include <gtest/gtest.h>

#include "hmmdefs/train/cepstral_norm.h"
#include "hmmdefs/train/global_stats.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

TEST(GlobalStats, MeanAndVarianceOfTheFrames) {
  GlobalStats g(2);
  const float x[4][2] = {{1, 10}, {2, 10}, {3, 13}, {6, 11}};
  for (const auto& f : x) g.add(f);
  std::vector<float> mean, var;
  g.finish(0.0f, mean, var);
  EXPECT_EQ(g.count(), 4);
  EXPECT_FLOAT_EQ(mean[0], 3.0f);
  EXPECT_FLOAT_EQ(mean[1], 11.0f);
  EXPECT_FLOAT_EQ(var[0], 3.5f);  // (4 + 1 + 0 + 9) / 4
  EXPECT_FLOAT_EQ(var[1], 1.5f);  // (1 + 1 + 4 + 0) / 4
  g.finish(2.0f, mean, var);      // floored
  EXPECT_FLOAT_EQ(var[1], 2.0f);
}

TEST(GlobalStats, TooFewFramesIsHtkError2021) {
  GlobalStats g(1);
  const float x = 1.0f;
  g.add(&x);
  std::vector<float> mean, var;
  EXPECT_EQ(expect_htk_error([&] { g.finish(0.0f, mean, var); }).code(), 2021);
}

TEST(GlobalStats, StreamStatsGoIntoEveryGaussian) {
  auto set = tiny_set({lr_model_text("P", {0.0f, 0.0f}, 1.0f, 0.5f)}, {"P"});
  HmmDef& p = *set->hs.find_physical("P");
  StreamStats s(set->hs, p);
  for (float v : {2.0f, 4.0f, 6.0f}) s.add(&v);
  const std::vector<float> floor_base = s.apply(p, true, 0.0f);
  for (int j = 1; j <= 2; ++j) {
    const MixPdf& g = *p.state(j).streams[0].mix[0].pdf;
    EXPECT_FLOAT_EQ(g.mean->v[0], 4.0f);
    EXPECT_NEAR(g.var->v[0], 8.0f / 3.0f, 1e-6);
  }
  EXPECT_EQ(floor_base.size(), 1u);
  // 0.01 x 8/3 in single precision, as HTK: 0.026666666.
  EXPECT_EQ(format_var_floors(floor_base, {1}, 0.01f),
            "~v varFloor1\n<Variance> 1\n 2.666666e-02\n");
}

TEST(CepstralNorm, SpeakersNewestFirstWithTheirMoments) {
  CmvAccumulator acc;
  acc.add("s1", user_frames_1d({1.0f, 3.0f}));
  acc.add("s2", user_frames_1d({5.0f}));
  acc.add("s1", user_frames_1d({2.0f}));
  EXPECT_EQ(acc.speakers(), (std::vector<std::string>{"s2", "s1"}));
  EXPECT_EQ(acc.format("s1", "USER", "nmv"),
            "<CEPSNORM> <USER>\n<NFRAMES> 3\n<MEAN> 1\n 2.000000e+00\n<VARIANCE> 1\n 6.666665e-01\n");
  EXPECT_EQ(acc.format("s2", "USER", "m"), "<CEPSNORM> <USER>\n<MEAN> 1\n 5.000000e+00\n");
  EXPECT_EQ(cmv_banner("mv"), std::string("Comptuting side based cepstral mean & variance normaliser"));
  EXPECT_EQ(cmv_banner("x"), nullptr);
}
