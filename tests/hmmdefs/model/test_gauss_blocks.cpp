// GaussBlocks against HTK's IDOutP written out in scalar code: the same
// float for every Gaussian, whatever its lane, block or group size, with
// HTK's variance clamping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "hmmdefs/model/gauss_blocks.h"
#include "htkio/base/error.h"

using namespace ghtk;

namespace {

// HTK: sum = gConst; sum += (x-m)^2 * (1/v) in dimension order; -0.5*sum.
float idoutp(const float* x, const float* m, const float* v, float gconst, int dim) {
  float sum = gconst;
  for (int k = 0; k < dim; ++k) {
    const float iv = 1.0f / std::min(std::max(v[k], 1e-30f), 1e30f);
    const float d = x[k] - m[k];
    sum += d * d * iv;
  }
  return -0.5f * sum;
}

}  // namespace

TEST(GaussBlocks, SameBitsAsHtksScalarSumForAnyGroupSize) {
  const int n = 37, dim = 33;  // more than one group, a partial last block
  std::vector<float> mean(n * dim), var(n * dim), gconst(n), x(dim);
  for (int g = 0; g < n; ++g) {
    gconst[g] = -100.0f + 3.7f * g;
    for (int k = 0; k < dim; ++k) {
      mean[g * dim + k] = 0.01f * ((g * 7 + k * 13) % 29) - 0.1f;
      var[g * dim + k] = 1e-3f * (1 + (g + k) % 11);
    }
  }
  var[5 * dim + 2] = 0.0f;     // clamped to 1e-30, as HTK's ConvDiagC
  var[9 * dim + 4] = 1e31f;    // clamped to 1e30
  for (int k = 0; k < dim; ++k) x[k] = 0.02f * k - 0.3f;
  for (int per_group : {1, 4}) {
    GaussBlocks b(n, dim, per_group);
    for (int g = 0; g < n; ++g) b.set(g, &mean[g * dim], &var[g * dim], gconst[g]);
    ASSERT_EQ(b.group_size(), GaussBlocks::kLanes * per_group);
    ASSERT_EQ(b.num_groups(), (n + b.group_size() - 1) / b.group_size());
    std::vector<float> out(b.group_size());
    for (int grp = 0; grp < b.num_groups(); ++grp) {
      b.eval(grp, x.data(), out.data());
      for (int i = 0; i < b.group_size(); ++i) {
        const int g = grp * b.group_size() + i;
        if (g >= n) break;
        const float want = idoutp(x.data(), &mean[g * dim], &var[g * dim], gconst[g], dim);
        uint32_t a, w;
        std::memcpy(&a, &out[i], 4);
        std::memcpy(&w, &want, 4);
        EXPECT_EQ(a, w) << "Gaussian " << g << " with groups of " << per_group << ": " << out[i]
                        << " vs " << want;
      }
    }
  }
}

TEST(GaussBlocks, GroupsAreOneOrFourBlocks) {
  EXPECT_THROW(GaussBlocks(8, 3, 2), HtkError);
}
