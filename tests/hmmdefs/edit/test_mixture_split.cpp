// HHEd's MU and TI/UT engines in process, with outcomes worked out from
// HTK's rules: a split halves the weight and moves the means by +-0.2
// standard deviations, the heaviest component (weight minus the times it
// was split) goes first; tied means are averaged, tied variances take the
// largest value.
#include <gtest/gtest.h>

#include <string>

#include "hmmdefs/edit/mixture_split.h"
#include "hmmdefs/edit/tying.h"
#include "hmmdefs/model/itemlist.h"
#include "htkio/base/report.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

ItemList items(HmmSet& hs, const std::string& text, char type) {
  size_t pos = 0;
  return parse_item_list(text, pos, hs, type);
}

const StreamElem& stream(const HmmSet& hs, const std::string& model, int state) {
  return hs.find_physical(model)->state(state).streams[0];
}

}  // namespace

TEST(MixtureSplit, SplitsTheHeaviestComponentFirst) {
  auto set = tiny_set({lr_model_text("A", {1.0f}, 4.0f, 0.5f)}, {"A"});
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  mix_up(set->hs, items(set->hs, "{A.state[2].mix}", 'p'), 2, quiet);
  const StreamElem& two = stream(set->hs, "A", 1);
  ASSERT_EQ(two.num_mix(), 2);
  EXPECT_FLOAT_EQ(two.mix[0].weight, 0.5f);
  EXPECT_FLOAT_EQ(two.mix[1].weight, 0.5f);
  EXPECT_FLOAT_EQ(two.mix[0].pdf->mean->v[0], 1.4f);  // sd 2: +-0.4
  EXPECT_FLOAT_EQ(two.mix[1].pdf->mean->v[0], 0.6f);
  EXPECT_FLOAT_EQ(two.mix[1].pdf->var->v[0], 4.0f);
  // One more: both weigh 0.5 and were split once; the first wins the tie.
  mix_up(set->hs, items(set->hs, "{A.state[2].mix}", 'p'), -1, quiet);
  const StreamElem& three = stream(set->hs, "A", 1);
  ASSERT_EQ(three.num_mix(), 3);
  EXPECT_FLOAT_EQ(three.mix[0].weight, 0.25f);
  EXPECT_FLOAT_EQ(three.mix[1].weight, 0.5f);
  EXPECT_FLOAT_EQ(three.mix[2].weight, 0.25f);
  EXPECT_FLOAT_EQ(three.mix[0].pdf->mean->v[0], 1.8f);
  EXPECT_FLOAT_EQ(three.mix[2].pdf->mean->v[0], 1.0f);
  EXPECT_NE(three.mix[0].pdf, three.mix[2].pdf);  // copies, not shared
}

TEST(MixtureSplit, OnlyDiagonalCovariances) {
  std::string full = lr_model_text("A", {1.0f}, 4.0f, 0.5f);
  const std::string var = "<VARIANCE> 1\n 4.000000e+00\n";
  ASSERT_NE(full.find(var), std::string::npos);
  full.replace(full.find(var), var.size(), "<INVCOVAR> 1\n 0.25\n");
  auto set = tiny_set({full}, {"A"});
  ASSERT_EQ(stream(set->hs, "A", 1).mix[0].pdf->ckind, CovKind::Full);
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  EXPECT_EQ(expect_htk_error([&] {
              mix_up(set->hs, items(set->hs, "{A.state[2].mix}", 'p'), 2, quiet);
            }).code(),
            2640);
}

TEST(Tying, MeansAreAveragedAndVariancesTakeTheLargest) {
  auto set = tiny_set({lr_model_text("A", {1.0f}, 4.0f, 0.5f), lr_model_text("B", {3.0f}, 9.0f, 0.5f)},
                      {"A", "B"});
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  tie_items(set->hs, items(set->hs, "{(A,B).state[2].mix[1].mean}", ' '), "mu", quiet);
  tie_items(set->hs, items(set->hs, "{(A,B).state[2].mix[1].cov}", ' '), "va", quiet);
  const MixPdf& a = *stream(set->hs, "A", 1).mix[0].pdf;
  const MixPdf& b = *stream(set->hs, "B", 1).mix[0].pdf;
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_FLOAT_EQ(a.mean->v[0], 2.0f);
  EXPECT_EQ(a.var, b.var);
  EXPECT_FLOAT_EQ(a.var->v[0], 9.0f);
  EXPECT_NE(set->hs.find_macro('u', "mu"), nullptr);
  // Untying gives A its own copy; B keeps the structure, no longer a macro.
  untie_items(set->hs, items(set->hs, "{A.state[2].mix[1].mean}", ' '), quiet);
  EXPECT_NE(a.mean, b.mean);
  EXPECT_FLOAT_EQ(a.mean->v[0], 2.0f);
}

TEST(Tying, StatesShareTheTypicalOne) {
  auto set = tiny_set({lr_model_text("A", {1.0f}, 4.0f, 0.5f), lr_model_text("B", {3.0f}, 0.5f, 0.5f)},
                      {"A", "B"});
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  tie_items(set->hs, items(set->hs, "{(A,B).state[2]}", ' '), "st", quiet);
  const HmmDef& a = *set->hs.find_physical("A");
  const HmmDef& b = *set->hs.find_physical("B");
  EXPECT_EQ(a.states[1], b.states[1]);
  // The typical state has the largest gConst: A's (variance 4).
  EXPECT_FLOAT_EQ(a.state(1).streams[0].mix[0].pdf->var->v[0], 4.0f);
}
