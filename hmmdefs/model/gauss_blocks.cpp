#include "hmmdefs/model/gauss_blocks.h"

#include <algorithm>
#include <cstring>

#include "htkio/base/cpu_clones.h"
#include "htkio/base/error.h"

namespace ghtk {

namespace {

typedef float Lanes __attribute__((vector_size(GaussBlocks::kLanes * sizeof(float))));

// K blocks of kLanes Gaussians: K independent chains of lane sums. No FMA
// (not in the "avx2" target): products are rounded as HTK rounds them.
template <int K>
inline void eval_blocks(const float* mu, const float* iv, const float* gc, int dim,
                        const float* x, float* out) {
  constexpr int L = GaussBlocks::kLanes;
  const size_t stride = static_cast<size_t>(dim) * L;
  Lanes sum[K];
  for (int k = 0; k < K; ++k) std::memcpy(&sum[k], gc + k * L, sizeof(Lanes));
  for (int d = 0; d < dim; ++d) {
    Lanes xd;
    for (int l = 0; l < L; ++l) xd[l] = x[d];
    for (int k = 0; k < K; ++k) {
      Lanes m, v;
      std::memcpy(&m, mu + k * stride + d * L, sizeof(Lanes));
      std::memcpy(&v, iv + k * stride + d * L, sizeof(Lanes));
      const Lanes diff = xd - m;
      sum[k] += diff * diff * v;
    }
  }
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < L; ++l) out[k * L + l] = -0.5f * sum[k][l];
}

GHTK_CPU_CLONES
void eval1(const float* mu, const float* iv, const float* gc, int dim, const float* x, float* out) {
  eval_blocks<1>(mu, iv, gc, dim, x, out);
}

GHTK_CPU_CLONES
void eval4(const float* mu, const float* iv, const float* gc, int dim, const float* x, float* out) {
  eval_blocks<4>(mu, iv, gc, dim, x, out);
}

}  // namespace

GaussBlocks::GaussBlocks(int n, int dim, int blocks_per_group)
    : dim_(dim), per_group_(blocks_per_group) {
  if (per_group_ != 1 && per_group_ != 4)
    raise(5000, "GaussBlocks: a group is 1 or 4 blocks");
  groups_ = (n + group_size() - 1) / group_size();
  const size_t blocks = static_cast<size_t>(groups_) * per_group_;
  mean_.assign(blocks * dim * kLanes, 0.0f);
  ivar_.assign(mean_.size(), 0.0f);
  gconst_.assign(blocks * kLanes, 0.0f);
}

void GaussBlocks::set(int g, const float* mean, const float* var, float gconst) {
  const size_t b = g / kLanes, lane = g % kLanes;
  for (int d = 0; d < dim_; ++d) {
    const size_t o = (b * dim_ + d) * kLanes + lane;
    mean_[o] = mean[d];
    ivar_[o] = 1.0f / std::min(std::max(var[d], 1e-30f), 1e30f);
  }
  gconst_[b * kLanes + lane] = gconst;
}

void GaussBlocks::eval(int group, const float* x, float* out) const {
  const size_t b = static_cast<size_t>(group) * per_group_;
  const float* mu = mean_.data() + b * dim_ * kLanes;
  const float* iv = ivar_.data() + b * dim_ * kLanes;
  const float* gc = gconst_.data() + b * kLanes;
  if (per_group_ == 4)
    eval4(mu, iv, gc, dim_, x, out);
  else
    eval1(mu, iv, gc, dim_, x, out);
}

}  // namespace ghtk
