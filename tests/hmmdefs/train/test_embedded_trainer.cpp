// The embedded trainer (HERest's engine) in process, on utterances whose
// re-estimates are known in closed form: with one emitting state every
// frame has occupation 1, so the new mean and variance are the frames'
// sample mean and variance and the self-loop probability is (T-1)/T; with
// well separated states the posteriors are 0 or 1 to within e^-40.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "hmmdefs/train/embedded_trainer.h"
#include "htkio/base/report.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

EmbeddedTrainerOptions plain_options() {
  EmbeddedTrainerOptions o;
  o.min_examples = 1;
  return o;
}

Transcription words(const std::vector<std::string>& names) {
  Transcription t;
  t.alternatives.emplace_back();
  for (const std::string& n : names) {
    Label l;
    l.name = n;
    t.alternatives.back().labels.push_back(l);
  }
  return t;
}

const MixPdf& gaussian(const HmmSet& hs, const std::string& model, int state) {
  return *hs.find_physical(model)->state(state).streams[0].mix[0].pdf;
}

struct Moments {
  double mean = 0, var = 0;
};
Moments moments(const std::vector<float>& x) {
  Moments m;
  for (float v : x) m.mean += v;
  m.mean /= x.size();
  for (float v : x) m.var += (v - m.mean) * (v - m.mean);
  m.var /= x.size();
  return m;
}

}  // namespace

TEST(EmbeddedTrainer, OneStateModelGetsTheSampleMomentsAndDurations) {
  auto set = tiny_set({lr_model_text("A", {0.5f}, 2.0f, 0.5f)}, {"A"});
  Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
  EmbeddedTrainer tr(set->hs, plain_options(), quiet);
  const std::vector<float> x = {1.0f, 2.0f, 4.0f, 3.0f, 0.5f};
  auto ws = tr.make_workspace();
  const std::vector<int> seq = tr.model_sequence(words({"A"}));
  ASSERT_EQ(seq, std::vector<int>{0});
  ASSERT_TRUE(tr.accumulate(*ws, seq, user_frames_1d(x), "u1", quiet));
  tr.add_totals(*ws);
  // P(O) before the update: the one path through the state.
  double expected_lp = std::log(0.5) * (x.size() - 1) + std::log(0.5);
  for (float v : x) expected_lp += log_gauss(v, 0.5, 2.0);
  EXPECT_NEAR(tr.total_log_prob(), expected_lp, 1e-4);
  EXPECT_EQ(tr.total_frames(), 5);
  tr.update(quiet);
  const Moments m = moments(x);
  const MixPdf& g = gaussian(set->hs, "A", 1);
  EXPECT_NEAR(g.mean->v[0], m.mean, 1e-6);
  EXPECT_NEAR(g.var->v[0], m.var, 1e-6);
  const TransMat& a = *set->hs.find_physical("A")->trans;
  EXPECT_NEAR(a.prob(1, 1), 4.0 / 5.0, 1e-6);
  EXPECT_NEAR(a.prob(1, 2), 1.0 / 5.0, 1e-6);
}

TEST(EmbeddedTrainer, UtterancesArePooled) {
  auto set = tiny_set({lr_model_text("A", {0.0f}, 1.0f, 0.5f)}, {"A"});
  Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
  EmbeddedTrainer tr(set->hs, plain_options(), quiet);
  const std::vector<float> u1 = {1.0f, 2.0f}, u2 = {0.0f, 1.0f, -1.0f, 2.0f};
  auto ws = tr.make_workspace();
  const std::vector<int> seq = tr.model_sequence(words({"A"}));
  ASSERT_TRUE(tr.accumulate(*ws, seq, user_frames_1d(u1), "u1", quiet));
  ASSERT_TRUE(tr.accumulate(*ws, seq, user_frames_1d(u2), "u2", quiet));
  tr.add_totals(*ws);
  tr.update(quiet);
  std::vector<float> all = u1;
  all.insert(all.end(), u2.begin(), u2.end());
  const Moments m = moments(all);
  EXPECT_NEAR(gaussian(set->hs, "A", 1).mean->v[0], m.mean, 1e-6);
  EXPECT_NEAR(gaussian(set->hs, "A", 1).var->v[0], m.var, 1e-6);
  // Self-loops: (2-1) + (4-1) of 6 frames; exits: 2 of 6.
  EXPECT_NEAR(set->hs.find_physical("A")->trans->prob(1, 1), 4.0 / 6.0, 1e-6);
}

TEST(EmbeddedTrainer, SeparatedStatesAndModelsSplitTheFrames) {
  auto set = tiny_set({lr_model_text("A", {0.0f, 10.0f}, 1.0f, 0.5f),
                       lr_model_text("B", {-10.0f}, 1.0f, 0.5f)},
                      {"A", "B"});
  Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
  EmbeddedTrainer tr(set->hs, plain_options(), quiet);
  const std::vector<float> x = {0.1f, -0.2f, 0.4f, 9.5f, 10.5f, -10.0f, -9.0f, -11.5f};
  auto ws = tr.make_workspace();
  ASSERT_TRUE(
      tr.accumulate(*ws, tr.model_sequence(words({"A", "B"})), user_frames_1d(x), "u", quiet));
  tr.add_totals(*ws);
  tr.update(quiet);
  const Moments s2 = moments({0.1f, -0.2f, 0.4f}), s3 = moments({9.5f, 10.5f}),
                b = moments({-10.0f, -9.0f, -11.5f});
  EXPECT_NEAR(gaussian(set->hs, "A", 1).mean->v[0], s2.mean, 1e-6);
  EXPECT_NEAR(gaussian(set->hs, "A", 2).mean->v[0], s3.mean, 1e-6);
  EXPECT_NEAR(gaussian(set->hs, "B", 1).mean->v[0], b.mean, 1e-6);
  EXPECT_NEAR(gaussian(set->hs, "A", 1).var->v[0], s2.var, 1e-6);
  EXPECT_NEAR(gaussian(set->hs, "B", 1).var->v[0], b.var, 1e-6);
  const TransMat& a = *set->hs.find_physical("A")->trans;
  EXPECT_NEAR(a.prob(1, 1), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(a.prob(2, 2), 1.0 / 2.0, 1e-6);
  EXPECT_NEAR(set->hs.find_physical("B")->trans->prob(1, 1), 2.0 / 3.0, 1e-6);
}

TEST(EmbeddedTrainer, VarianceFloorAndTooFewExamples) {
  auto set = tiny_set({lr_model_text("A", {0.0f}, 1.0f, 0.5f), lr_model_text("B", {5.0f}, 1.0f, 0.5f)},
                      {"A", "B"});
  std::string log;
  Reporter rep("HERest", &log, 1);
  EmbeddedTrainerOptions o = plain_options();
  o.min_var = 0.5;
  EmbeddedTrainer tr(set->hs, o, rep);
  auto ws = tr.make_workspace();
  ASSERT_TRUE(tr.accumulate(*ws, tr.model_sequence(words({"A"})), user_frames_1d({1.0f, 1.1f, 0.9f}),
                            "u", rep));
  tr.add_totals(*ws);
  tr.update(rep);
  EXPECT_FLOAT_EQ(gaussian(set->hs, "A", 1).var->v[0], 0.5f);  // sample variance 0.0067
  EXPECT_FLOAT_EQ(gaussian(set->hs, "B", 1).mean->v[0], 5.0f);  // no examples: copied
  EXPECT_NE(log.find("WARNING [-2331]  UpdateModels: B[2] copied: only 0 egs"), std::string::npos)
      << log;
  EXPECT_NE(log.find("Total 1 floored variance elements in 1 different mixes"), std::string::npos)
      << log;
}

TEST(EmbeddedTrainer, WorkspacesGiveTheSameTotalsInAnySplit) {
  const std::vector<std::vector<float>> utts = {{0.3f, 1.2f, 2.2f}, {5.0f, 4.1f}, {-1.0f, 0.0f, 1.0f, 2.0f}};
  std::string accs[2];
  for (int split = 0; split < 2; ++split) {
    auto set = tiny_set({lr_model_text("A", {0.0f, 2.0f}, 1.0f, 0.6f)}, {"A"});
    Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
    EmbeddedTrainer tr(set->hs, plain_options(), quiet);
    auto w1 = tr.make_workspace(), w2 = tr.make_workspace();
    const std::vector<int> seq = tr.model_sequence(words({"A"}));
    for (size_t u = 0; u < utts.size(); ++u)
      ASSERT_TRUE(tr.accumulate(split && u % 2 ? *w2 : *w1, seq, user_frames_1d(utts[u]), "u", quiet));
    tr.add_totals(*w2);
    tr.add_totals(*w1);
    accs[split] = tr.format_accs();
  }
  EXPECT_EQ(accs[0], accs[1]);
}

TEST(EmbeddedTrainer, DataAndLabelsAreChecked) {
  auto set = tiny_set({lr_model_text("A", {0.0f}, 1.0f, 0.5f)}, {"A"});
  Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
  EmbeddedTrainer tr(set->hs, plain_options(), quiet);
  EXPECT_EQ(expect_htk_error([&] { tr.model_sequence(words({"Z"})); }).code(), 7321);
  auto ws = tr.make_workspace();
  Observations two_dims = user_frames({{1.0f, 2.0f}, {3.0f, 4.0f}});
  EXPECT_EQ(expect_htk_error([&] { tr.accumulate(*ws, {0}, two_dims, "u", quiet); }).code(), 7350);
  EXPECT_TRUE(tr.model_sequence(Transcription()).empty());
}
