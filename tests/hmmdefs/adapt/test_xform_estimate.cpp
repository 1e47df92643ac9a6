// The estimation engine in process: data that are exactly an affine map of
// the means give that map back as the MLLR mean transform (the closed-form
// solution); classes with too little data get no transform; the HADAPT
// settings and their errors.
#include <gtest/gtest.h>

#include "hmmdefs/adapt/adapt_settings.h"
#include "hmmdefs/adapt/apply_xform.h"
#include "hmmdefs/adapt/xform_estimate.h"
#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;

namespace {

struct Gaussians {
  std::vector<MixPdf> pdfs;
  BaseClassPtr bc = std::make_shared<BaseClass>();
  explicit Gaussians(const std::vector<std::vector<float>>& means) : pdfs(means.size()) {
    bc->classes.resize(1);
    for (size_t i = 0; i < means.size(); ++i) {
      pdfs[i].mean = std::make_shared<ParamVec>(ParamVec{"", means[i]});
      pdfs[i].var =
          std::make_shared<ParamVec>(ParamVec{"", std::vector<float>(means[i].size(), 0.5f)});
    }
    for (MixPdf& p : pdfs) bc->classes[0].push_back({nullptr, 2, 1, 1, &p});
  }
};

TEST(XFormEstimate, MllrMeanRecoversAnExactAffineMap) {
  Gaussians g({{0, 0}, {1, 0}, {0, 1}, {2, 3}});
  const float A[2][2] = {{1.5f, -0.5f}, {0.25f, 2.0f}}, b[2] = {0.5f, -1.0f};
  AdaptSettings s;
  s.split_thresh = 0.0f;
  SpeakerStats st(*g.bc, XFormKind::MllrMean, class_blocks(*g.bc, s));
  int t = 1;
  for (const MixPdf& p : g.pdfs) {
    const std::vector<float>& m = p.mean->v;
    const float o[2] = {A[0][0] * m[0] + A[0][1] * m[1] + b[0],
                        A[1][0] * m[0] + A[1][1] * m[1] + b[1]};
    for (int k = 0; k < 10; ++k) st.add(st.component_of(&p), t++, 1.0, o);
  }
  XFormEstimateLog log;
  const AdaptXForm x = estimate_xform(g.bc, nullptr, st, s, log);
  ASSERT_EQ(x.xforms.size(), 1u);
  EXPECT_EQ(x.assign, std::vector<int>{1});
  const LinXForm& xf = x.xforms[0];
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(xf.bias[i], b[i], 1e-4);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(xf.blocks[0].m[i * 2 + j], A[i][j], 1e-4);
  }
  // Applied to a mean, the transform gives the data's centre.
  std::vector<float> m = {2, 3};
  apply_lin_xform(xf, m);
  EXPECT_NEAR(m[0], 2.0, 1e-4);
  EXPECT_NEAR(m[1], 5.5, 1e-4);
}

TEST(XFormEstimate, ClassBelowTheSplitThresholdGetsNoTransform) {
  Gaussians g({{0, 0}, {1, 0}, {0, 1}});
  AdaptSettings s;  // SPLITTHRESH 1000: 3 frames are too few
  SpeakerStats st(*g.bc, XFormKind::MllrMean, class_blocks(*g.bc, s));
  const float o[2] = {0, 0};
  for (int i = 0; i < 3; ++i) st.add(i, i + 1, 1.0, o);
  XFormEstimateLog log;
  const AdaptXForm x = estimate_xform(g.bc, nullptr, st, s, log);
  EXPECT_TRUE(x.xforms.empty());
  EXPECT_EQ(x.assign, std::vector<int>{0});
}

TEST(AdaptSettings, ConfigVariablesAsHtk) {
  Config c;
  c.set("HADAPT", "TRANSKIND", "CMLLR");
  c.set("HADAPT", "CMLLRSPLITTHRESH", "200");
  c.set("HADAPT", "BLOCKSIZE", "IntVec 3 13 13 13");
  c.set("HADAPT", "USEBIAS", "F");
  const AdaptSettings s = AdaptSettings::from_config(c);
  EXPECT_EQ(s.kind, XFormKind::Cmllr);
  EXPECT_EQ(s.split_thresh, 200.0f);
  EXPECT_EQ(s.block_size, (std::vector<int>{13, 13, 13}));
  EXPECT_FALSE(s.use_bias);
}

TEST(AdaptSettings, ErrorsAre999) {
  Config c;
  c.set("HADAPT", "TRANSKIND", "MLLRCOV");
  EXPECT_EQ(ghtk::test::expect_htk_error([&] { AdaptSettings::from_config(c); }).code(), 999);
  EXPECT_EQ(ghtk::test::expect_htk_error([] { parse_conf_int_vec("3 13 13 13"); }).code(), 999);
  EXPECT_EQ(ghtk::test::expect_htk_error([] { parse_conf_int_vec("IntVec 2 13 13 13"); }).code(),
            999);
  Config d;
  d.set("HADAPT", "SAVESPKRMODELS", "T");
  EXPECT_EQ(ghtk::test::expect_htk_error([&] { AdaptSettings::from_config(d); }).code(), 999);
}

}  // namespace
