// Tied-mixture and discrete output probabilities against values computed
// by hand from HTK's definitions (HModel's SOutP, PrecomputeTMix,
// DProb2Short).
#include <gtest/gtest.h>

#include <cmath>

#include "hmmdefs/model/tied_discrete.h"

using namespace ghtk;

namespace {

// 1-D Gaussian N(mean, 1) with HTK's gConst log(2 pi).
MixPdfPtr gauss(float mean) {
  auto mp = std::make_shared<MixPdf>();
  mp->mean = std::make_shared<ParamVec>(ParamVec{"", {mean}});
  mp->var = std::make_shared<ParamVec>(ParamVec{"", {1.0f}});
  mp->gconst = static_cast<float>(std::log(TPI));
  return mp;
}

double log_n(double x, double mean) { return -0.5 * (std::log(TPI) + (x - mean) * (x - mean)); }

TiedPool pool3() { return TiedPool{"p", {gauss(0.0f), gauss(1.0f), gauss(10.0f)}}; }

StreamElem weights(std::vector<float> w, const TiedPool& pool) {
  StreamElem se;
  for (size_t m = 0; m < w.size(); ++m) se.mix.push_back({w[m], pool.mixes[m]});
  return se;
}

}  // namespace

TEST(DiscreteProb, ShortsAreScaledLogs) {
  EXPECT_EQ(dprob_to_short(1.0f), 0);
  EXPECT_EQ(dprob_to_short(0.5f), static_cast<short>(std::log(0.5f) * -2371.8));  // 1644
  EXPECT_EQ(dprob_to_short(0.5f), 1644);
  EXPECT_EQ(dprob_to_short(1e-6f), DLOGZERO);
  EXPECT_EQ(short_to_dprob(DLOGZERO), LZERO);
  EXPECT_NEAR(short_to_dprob(1644), 0.5, 1e-3);
}

TEST(DiscreteProb, SymbolLooksUpItsShort) {
  StreamElem se;
  se.dprob = {1644, DLOGZERO, 0};
  EXPECT_FLOAT_EQ(discrete_log_prob(se, 1, false), static_cast<float>(1644 / -2371.8));
  EXPECT_FLOAT_EQ(discrete_log_prob(se, 3, false), 0.0f);
  EXPECT_FLOAT_EQ(discrete_log_prob(se, 2, false), static_cast<float>(32767 / -2371.8));  // about -13.8
  EXPECT_EQ(discrete_log_prob(se, 2, true), LZERO);  // DISCRETELZERO
}

TEST(TiedProb, ThresholdKeepsGaussiansNearTheBest) {
  TiedPool pool = pool3();
  TiedFrame f;
  precompute_tied(pool, std::vector<float>{0.2f}.data(), 10.0f, 0, f);
  ASSERT_EQ(f.top.size(), 2u);  // N(10) is 48 below the best: pruned
  EXPECT_EQ(f.top[0].index, 1);
  EXPECT_EQ(f.top[1].index, 2);
  EXPECT_FLOAT_EQ(f.max_log, static_cast<float>(log_n(0.2, 0.0)));
  EXPECT_FLOAT_EQ(f.top[1].prob, static_cast<float>(std::exp(log_n(0.2, 1.0) - log_n(0.2, 0.0))));
  StreamElem se = weights({0.25f, 0.25f, 0.5f}, pool);
  double expect = std::log(0.25 * std::exp(log_n(0.2, 0.0)) + 0.25 * std::exp(log_n(0.2, 1.0)));
  EXPECT_NEAR(tied_log_prob(f, se), expect, 1e-5);
}

TEST(TiedProb, TopMKeepsThatMany) {
  TiedPool pool = pool3();
  TiedFrame f;
  precompute_tied(pool, std::vector<float>{9.0f}.data(), 10.0f, 1, f);
  ASSERT_EQ(f.top.size(), 1u);
  EXPECT_EQ(f.top[0].index, 3);
  EXPECT_FLOAT_EQ(f.top[0].prob, 1.0f);
  StreamElem se = weights({0.5f, 0.5f, 0.0f}, pool);
  EXPECT_EQ(tied_log_prob(f, se), LZERO);  // the only kept Gaussian has weight 0
  precompute_tied(pool, std::vector<float>{9.0f}.data(), 10.0f, 5, f);
  EXPECT_EQ(f.top.size(), 3u);  // more than the pool: all of it
}
