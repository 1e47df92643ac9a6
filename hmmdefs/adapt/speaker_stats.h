// The statistics of one speaker's data for estimating an adaptation
// transform (HTK's RegAcc, filled by AccAdaptFrame): for every Gaussian of
// the base classes its occupation and the occupation-weighted sum of the
// observations, kept in single precision and summed frame by frame in
// HTK's order (so the transforms agree with HTK's); for CMLLR also, per
// base class, the outer products of the observations weighted by the
// inverse variances of the class's Gaussians at each frame.
#pragma once
#include <unordered_map>
#include <vector>

#include "hmmdefs/adapt/adapt_xform.h"

namespace ghtk {

// HTK's inverse variance as HERest holds it (ConvDiagC: 1.0/var in
// double, stored in float).
inline float inv_var(const MixPdf& mp, int i) { return static_cast<float>(1.0 / mp.var->v[i]); }

class SpeakerStats {
 public:
  // blocks: the block sizes of each class's transform (class b at b-1).
  // HtkError 999 for a Gaussian without diagonal covariance (as HTK).
  SpeakerStats(const BaseClass& bc, XFormKind kind, const std::vector<std::vector<int>>& blocks);

  // The component number of a Gaussian (-1 if in no class).
  int component_of(const MixPdf* pdf) const;
  // Gaussian `comp` has occupation lr at frame t for observation obs
  // (its stream's part).
  void add(int comp, int t, double lr, const float* obs);
  // Closes the last frame (HTK's UpdateBaseAccs at a speaker's end).
  void flush();
  void clear();

  struct Component {
    const MixPdf* pdf = nullptr;
    int cls = 0;  // 0-based class
    float occ = 0.0f;
    std::vector<float> sum;
  };
  // Per class (CMLLR): one lower triangle per row of the transform, over
  // the row's block, row-major (j, k <= j).
  struct ClassOuter {
    std::vector<double> inv_var_occ;  // this frame's sum of lr / var, per dim
    std::vector<float> last_obs;
    std::vector<std::vector<float>> tri;  // per dim: block x block lower triangle
    std::vector<int> block_of_dim, block_start;
  };
  const std::vector<Component>& components() const { return comps_; }
  const std::vector<int>& class_components(int cls) const { return by_class_[cls]; }
  const ClassOuter& outer(int cls) const { return outer_[cls]; }
  bool has_outer() const { return !outer_.empty(); }

 private:
  void close_frame();
  std::vector<Component> comps_;
  std::vector<std::vector<int>> by_class_;
  std::unordered_map<const MixPdf*, int> index_;
  std::vector<ClassOuter> outer_;
  int frame_ = -1;
};

}  // namespace ghtk
