// HHEd's FC: a diagonal-covariance set becomes a full-covariance one, each
// Gaussian's inverse covariance the diagonal matrix of its inverse
// variances (HTK's ConvDiagC then FullCovarCommand); a variance macro
// ~v becomes an inverse covariance macro ~i of the same name.
#pragma once
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// HtkError 2640 unless every Gaussian of hs is diagonal.
void to_full_covariance(HmmSet& hs);

}  // namespace ghtk
