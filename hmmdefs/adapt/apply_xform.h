// Applying an adaptation transform as HTK's HAdapt does for recognition
// (HVite -k): MLLRMEAN transforms move the means of each class's Gaussians
// (ApplyHMMSetXForm, starting again from the original means for each
// speaker); CMLLR transforms move the observations instead
// (ApplyCompFXForm) and add half their log determinant to each Gaussian's
// log likelihood. Arithmetic in single precision in HTK's order.
#pragma once
#include <unordered_map>
#include <vector>

#include "hmmdefs/adapt/adapt_xform.h"

namespace ghtk {

// HTK's ApplyXForm2Vector: v <- A v (+ bias), block by block.
void apply_lin_xform(const LinXForm& xf, std::vector<float>& v);
void apply_lin_xform(const LinXForm& xf, float* v, int n);

// The original means of a set's Gaussians (HTK's MInfo), so that each
// speaker's transform starts from the speaker-independent models.
class MeanStore {
 public:
  // Adapts the means of every class's Gaussians with x (restoring the
  // originals first). HtkError 999 when a transform does not fit a mean.
  void apply(const AdaptXForm& x);
  // Puts back the original means.
  void restore();

 private:
  std::unordered_map<MixPdf*, std::vector<float>> original_;
};

// The one feature-space transform of a CMLLR set whose classes all use
// the same transform (HTK's per-Gaussian observation transform, shared);
// null when no class has one. HtkError 999 for classes with different
// transforms (not supported) or another kind.
const LinXForm* shared_feature_xform(const AdaptXForm& x);

}  // namespace ghtk
