// Observation likelihoods against hand-computed values, and the compiled
// (vectorised) view against the reference computation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {

const double kLog2Pi = std::log(2 * M_PI);

HmmSet load_text(const std::string& mmf) {
  static int n = 0;
  ghtk::test::TempDir dir;
  std::string f = dir / ("m" + std::to_string(++n));
  ghtk::test::spit(f, mmf);
  return load_hmm_set({f}, "", MmfConfig{});
}

const StateInfo& state2(const HmmSet& hs) { return *hs.physical_hmms()[0]->states[1]; }

const char* kTrans = "<TRANSP> 3\n0 1 0\n0 0.5 0.5\n0 0 0\n<ENDHMM>\n";

TEST(LogAdd, HtkConventions) {
  EXPECT_NEAR(log_add(std::log(0.2), std::log(0.3)), std::log(0.5), 1e-12);
  EXPECT_LT(log_add(LZERO, LZERO), LSMALL);  // HTK: LZERO + log 2, still "zero"
  EXPECT_EQ(log_add(-3.0, LZERO), -3.0);
  EXPECT_EQ(log_add(LZERO, -3.0), -3.0);
  // Below exp(-23) of the larger term the smaller one is dropped.
  EXPECT_EQ(log_add(0.0, -30.0), 0.0);
}

TEST(Likelihood, DiagonalGaussianByHand) {
  HmmSet hs = load_text(std::string("~o <VECSIZE> 2 <USER>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<MEAN> 2 1 2 <VARIANCE> 2 0.5 2\n") + kTrans);
  const MixPdf& g = *state2(hs).streams[0].mix[0].pdf;
  EXPECT_NEAR(g.gconst, 2 * kLog2Pi, 1e-6);  // log 0.5 + log 2 = 0
  float x[2] = {2, 0};
  double want = -kLog2Pi - 2;  // -0.5 (gConst + 1/0.5 + 4/2)
  EXPECT_NEAR(gaussian_log_prob(g, x), want, 1e-6);
  EXPECT_NEAR(state_log_prob(hs.opts, state2(hs), x), want, 1e-6);
  CompiledHmmSet c(hs);
  EXPECT_NEAR(c.state_log_prob(1, x), want, 1e-6);
  EXPECT_NEAR(c.gaussian_log_prob(g.index, x), want, 1e-6);
}

TEST(Likelihood, MixtureLogSumAndMinMix) {
  HmmSet hs = load_text(std::string("~o <VECSIZE> 1 <USER>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<NUMMIXES> 3\n"
                                    "<MIXTURE> 1 0.3 <MEAN> 1 0 <VARIANCE> 1 1\n"
                                    "<MIXTURE> 2 0.699999 <MEAN> 1 3 <VARIANCE> 1 4\n"
                                    "<MIXTURE> 3 0.000001 <MEAN> 1 1 <VARIANCE> 1 0.0001\n") + kTrans);
  float x[1] = {1};
  auto normal = [](double x, double m, double v) { return std::exp(-0.5 * (x - m) * (x - m) / v) / std::sqrt(2 * M_PI * v); };
  // The third component (weight <= MINMIX) does not count, though it would dominate.
  double want = std::log(0.3 * normal(1, 0, 1) + 0.699999 * normal(1, 3, 4));
  EXPECT_NEAR(state_log_prob(hs.opts, state2(hs), x), want, 1e-6);
  CompiledHmmSet c(hs);
  EXPECT_NEAR(c.state_log_prob(1, x), want, 1e-6);
}

TEST(Likelihood, StreamWeights) {
  HmmSet hs = load_text(std::string("~o <STREAMINFO> 2 1 1 <USER>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<SWEIGHTS> 2 0.8 0.2\n"
                                    "<STREAM> 1 <MEAN> 1 0 <VARIANCE> 1 1\n"
                                    "<STREAM> 2 <MEAN> 1 1 <VARIANCE> 1 2\n") + kTrans);
  EXPECT_EQ(hs.opts.vec_size, 2);
  float x[2] = {0.5f, 2.0f};
  double l1 = -0.5 * (kLog2Pi + 0.25), l2 = -0.5 * (kLog2Pi + std::log(2.0) + 0.5);
  double want = 0.8 * l1 + 0.2 * l2;
  EXPECT_NEAR(state_log_prob(hs.opts, state2(hs), x), want, 1e-6);
  CompiledHmmSet c(hs);
  EXPECT_NEAR(c.state_log_prob(1, x), want, 1e-6);
}

TEST(Likelihood, FullCovarianceByHand) {
  HmmSet hs = load_text(std::string("~o <VECSIZE> 2 <USER> <FULLC>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<MEAN> 2 0 0 <INVCOVAR> 2 2 0.5 1\n") + kTrans);
  const MixPdf& g = *state2(hs).streams[0].mix[0].pdf;
  double gconst = 2 * kLog2Pi - std::log(2 * 1 - 0.25);  // log|Sigma| = -log|A|
  EXPECT_NEAR(g.gconst, gconst, 1e-6);
  float x[2] = {1, 1};
  double want = -0.5 * (gconst + 2 + 2 * 0.5 + 1);
  EXPECT_NEAR(gaussian_log_prob(g, x), want, 1e-6);
  CompiledHmmSet c(hs);
  EXPECT_NEAR(c.state_log_prob(1, x), want, 1e-6);
}

TEST(Likelihood, FullCovarianceNotPositiveDefinite) {
  ghtk::test::TempDir dir;
  ghtk::test::spit(dir / "m", std::string("~o <VECSIZE> 2 <USER> <FULLC>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 "
                                          "<STATE> 2 <MEAN> 2 0 0 <INVCOVAR> 2 1 2 1\n") + kTrans);
  HtkError e = ghtk::test::expect_htk_error([&] { load_hmm_set({dir / "m"}, "", MmfConfig{}); });
  EXPECT_EQ(e.frames().front().code, 5220);
}

TEST(Likelihood, CompiledMatchesReferenceOnGraspModels) {
  HmmSet hs = load_hmm_set({ghtk::test::golden("htk/hmm10/hmmdefs")}, ghtk::test::golden("htk/models.lst"),
                           MmfConfig{});
  CompiledHmmSet c(hs);
  EXPECT_EQ(c.num_states(), hs.num_states_indexed());
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> x(33);
  for (int t = 0; t < 20; ++t) {
    for (float& v : x) v = u(rng);
    for (const HmmDef* h : hs.physical_hmms())
      for (int i = 1; i + 1 < h->num_states; ++i) {
        const StateInfo& si = *h->states[i];
        double ref = state_log_prob(hs.opts, si, x.data());
        EXPECT_NEAR(c.state_log_prob(si.index, x.data()), ref, 1e-5 * std::fabs(ref) + 1e-4);
      }
  }
}

TEST(GConst, RecomputedAsHtkWritesIt) {
  // HCompV and HERest wrote these gConsts; recomputing gives the same text.
  for (const char* f : {"htk/hmm0/hmmdefs", "htk/hmm2/hmmdefs"}) {
    HmmSet hs = load_hmm_set({ghtk::test::golden(f)}, ghtk::test::golden("htk/models.lst"), MmfConfig{});
    for (HmmDef* h : hs.physical_hmms())
      for (auto& s : h->states)
        if (s) {
          MixPdf& g = *s->streams[0].mix[0].pdf;
          float before = g.gconst;
          fix_gconst(g);
          EXPECT_EQ(strf("%e", before), strf("%e", g.gconst)) << f << " " << h->name;
        }
  }
}

TEST(VarFloor, RaisesVariancesAndRefreshesGConst) {
  HmmSet hs = load_text(std::string("~o <VECSIZE> 2 <USER>\n~v \"varFloor1\" <VARIANCE> 2 0.1 0.1\n"
                                    "~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<MEAN> 2 0 0 <VARIANCE> 2 0.01 0.5\n") + kTrans);
  MixPdf& g = *state2(hs).streams[0].mix[0].pdf;
  EXPECT_EQ(apply_var_floor(hs), 1);
  EXPECT_FLOAT_EQ(g.var->v[0], 0.1f);
  EXPECT_FLOAT_EQ(g.var->v[1], 0.5f);
  EXPECT_NEAR(g.gconst, 2 * kLog2Pi + std::log(0.1) + std::log(0.5), 1e-5);
  EXPECT_EQ(apply_var_floor(hs), 0);
}

TEST(VarFloor, MissingFloorMacroIsAnError) {
  HmmSet hs = load_text(std::string("~o <VECSIZE> 2 <USER>\n~h \"m\" <BEGINHMM> <NUMSTATES> 3 <STATE> 2\n"
                                    "<MEAN> 2 0 0 <VARIANCE> 2 0.01 0.5\n") + kTrans);
  EXPECT_EQ(ghtk::test::expect_htk_error([&] { apply_var_floor(hs); }).code(), 7023);
}

TEST(TransMat, ProbabilitiesStoredAsHtkLogs) {
  TransMat t;
  t.n = 2;
  t.logp.assign(4, 0.0f);
  t.set_prob(0, 1, 0.25);
  t.set_prob(0, 0, 0.0);
  EXPECT_FLOAT_EQ(t.log_prob(0, 1), std::log(0.25f));
  EXPECT_EQ(t.log_prob(0, 0), static_cast<float>(LZERO));
  EXPECT_EQ(t.prob(0, 0), 0.0);
  EXPECT_NEAR(t.prob(0, 1), 0.25, 1e-7);
}

}  // namespace
