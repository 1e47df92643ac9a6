// HHEd's MD and JO engines in process, with outcomes worked out by hand:
// two components merge into the moment-matched Gaussian; HTK's removal of
// defunct components moves the last one into the gap unchecked; a pool
// bigger than the components is filled by splitting the heaviest, the
// halves in HTK's order.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "hmmdefs/edit/mix_down.h"
#include "hmmdefs/edit/mixture_join.h"
#include "hmmdefs/model/itemlist.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "tests/support/testing.h"
#include "tests/support/tiny_models.h"

using namespace ghtk;
using namespace ghtk::test;

namespace {

MixtureElem gaussian(float w, float mean, float var) {
  auto p = std::make_shared<MixPdf>();
  p->mean = std::make_shared<ParamVec>();
  p->mean->v = {mean};
  p->var = std::make_shared<ParamVec>();
  p->var->v = {var};
  return {w, p};
}

}  // namespace

TEST(MixDown, TwoComponentsMergeIntoTheirMomentMatchedGaussian) {
  StreamElem ste;
  ste.mix = {gaussian(0.5f, -1.0f, 1.0f), gaussian(0.5f, 1.0f, 1.0f)};
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  down_mix(ste, "A", 1, quiet);
  ASSERT_EQ(ste.num_mix(), 1);
  EXPECT_FLOAT_EQ(ste.mix[0].weight, 1.0f);
  EXPECT_FLOAT_EQ(ste.mix[0].pdf->mean->v[0], 0.0f);
  EXPECT_FLOAT_EQ(ste.mix[0].pdf->var->v[0], 2.0f);  // 1 + the spread of the means
}

TEST(MixDown, ThreeToTwoMergesTheClosestPair) {
  StreamElem ste;
  ste.mix = {gaussian(0.25f, 0.0f, 1.0f), gaussian(0.5f, 10.0f, 1.0f), gaussian(0.25f, 0.2f, 1.0f)};
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  down_mix(ste, "A", 2, quiet);
  ASSERT_EQ(ste.num_mix(), 2);
  EXPECT_FLOAT_EQ(ste.mix[0].weight, 0.5f);
  EXPECT_NEAR(ste.mix[0].pdf->mean->v[0], 0.1f, 1e-6);
  EXPECT_NEAR(ste.mix[0].pdf->var->v[0], 1.01f, 1e-6);
  EXPECT_FLOAT_EQ(ste.mix[1].pdf->mean->v[0], 10.0f);
}

TEST(MixDown, DefunctRemovalLeavesASwappedInDefunctAsHtk) {
  StreamElem ste;
  ste.mix = {gaussian(0.5f, 1, 1), gaussian(0.0f, 2, 1), gaussian(0.5f, 3, 1), gaussian(0.0f, 4, 1)};
  EXPECT_EQ(remove_defunct(ste), 1);
  ASSERT_EQ(ste.num_mix(), 3);
  EXPECT_FLOAT_EQ(ste.mix[1].pdf->mean->v[0], 4.0f);  // the last took the gap, not re-checked
}

TEST(MixDown, RejectsFullCovariance) {
  StreamElem ste;
  ste.mix = {gaussian(0.5f, 0, 1), gaussian(0.5f, 1, 1)};
  ste.mix[1].pdf->ckind = CovKind::Full;
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  HtkError e = expect_htk_error([&] { down_mix(ste, "A", 1, quiet); });
  EXPECT_EQ(e.code(), 2640);
}

TEST(MixtureJoin, PoolLargerThanTheComponentsSplitsTheHeaviest) {
  auto set = tiny_set({lr_model_text("A", {1.0f}, 4.0f, 0.5f)}, {"A"});
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  size_t pos = 0;
  const std::string spec = "{A.state[2].mix}";
  ItemList l = parse_item_list(spec, pos, set->hs, 'p');
  tie_pdfs(set->hs, l, "pool", JoinSettings{2, 1.0f}, quiet);
  const StreamElem& ste = set->hs.find_physical("A")->state(1).streams[0];
  ASSERT_EQ(ste.num_mix(), 2);
  EXPECT_EQ(ste.mix[0].pdf->macro, "pool1");
  EXPECT_EQ(ste.mix[1].pdf->macro, "pool2");
  // +-0.2 sd (sd 2); the second half goes before the first of equal
  // weight, as in HTK's AddJMix.
  EXPECT_FLOAT_EQ(ste.mix[0].pdf->mean->v[0], 0.6f);
  EXPECT_FLOAT_EQ(ste.mix[1].pdf->mean->v[0], 1.4f);
  // Symmetric about the old mean: equal weights.
  EXPECT_FLOAT_EQ(ste.mix[0].weight, 0.5f);
  EXPECT_FLOAT_EQ(ste.mix[1].weight, 0.5f);
}

TEST(MixtureJoin, NeedsJoSettings) {
  auto set = tiny_set({lr_model_text("A", {1.0f}, 4.0f, 0.5f)}, {"A"});
  Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  size_t pos = 0;
  const std::string spec = "{A.state[2].mix}";
  ItemList l = parse_item_list(spec, pos, set->hs, 'p');
  HtkError e = expect_htk_error([&] { tie_pdfs(set->hs, l, "pool", JoinSettings{}, quiet); });
  EXPECT_EQ(e.code(), 2634);
}
