// Diagonal-covariance Gaussians evaluated exactly as HTK 3.4.1 evaluates
// one (HModel IDOutP, single precision): sum = gConst, then
// sum += (x-m)*(x-m)*(1/v) dimension by dimension, result -0.5*sum, with
// the variances clamped to [1e-30, 1e30] and inverted in float as
// ConvDiagC does. The Gaussians are stored lane-interleaved, kLanes to a
// vector, and one call evaluates a group of blocks_per_group * kLanes of
// them; every lane sums one Gaussian in HTK's order, so vectorising
// reorders no float operation and every instruction set gives HTK's bits.
// Both the trainers and the decoder evaluate their Gaussians here.
#pragma once
#include <vector>

namespace ghtk {

class GaussBlocks {
 public:
  static constexpr int kLanes = 8;

  GaussBlocks() = default;
  // n Gaussians of dimension dim; blocks_per_group is 1 or 4 (a group of
  // four independent sums lets the CPU overlap them).
  GaussBlocks(int n, int dim, int blocks_per_group);
  // Gaussian g (0-based): dim means and variances, and its gConst.
  void set(int g, const float* mean, const float* var, float gconst);

  int group_size() const { return kLanes * per_group_; }
  int num_groups() const { return groups_; }
  // The log densities of group `group`'s Gaussians at x, into
  // out[0 .. group_size()).
  void eval(int group, const float* x, float* out) const;
  // The stored inverse variances (they identify the models' parameters).
  const std::vector<float>& inverse_variances() const { return ivar_; }

 private:
  int dim_ = 0, per_group_ = 1, groups_ = 0;
  std::vector<float> mean_, ivar_;  // [block][dim][lane]
  std::vector<float> gconst_;       // [block][lane]
};

}  // namespace ghtk
