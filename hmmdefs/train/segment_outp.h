// State output log-probabilities in HTK 3.4.1's exact arithmetic, for the
// single-model trainers (HInit, HRest). HTK sums a Gaussian's exponent in
// single precision, frame by frame in dimension order; the trainers'
// segmentations and convergence tests see those rounded values, so
// reproducing HTK's numbers digit for digit needs the same order. (HTK's
// HInit and HRest divide by the variances, DOutP; HERest and HVite use the
// inverted ones, IDOutP, which gauss_blocks.h evaluates vectorised.)
#pragma once
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// log N(x; mean, diag var) as HTK's DOutP: float sum from gConst.
float diag_logp(const MixPdf& mp, const float* x);
// log N(x; mean, inverse covariance) as HTK's FOutP (off-diagonal terms
// first, doubled, then gConst and the diagonal).
float full_logp(const MixPdf& mp, const float* x);
// HTK's MOutP for the kinds supported here (DIAGC, FULLC).
float mix_logp(const MixPdf& mp, const float* x);

// HTK's CovInvert: replaces the covariance c by its inverse (Choleski in
// double) and returns log det(c), summed in float as HTK. HtkError 5220
// when c is not positive definite.
float cov_invert(TriMat& c);
// HTK's CovDet: log det(c) of a positive definite c.
float cov_det(const TriMat& c);
// gConst of a FULLC Gaussian from the log determinant of its covariance.
void fix_full_gconst(MixPdf& mp, float ldet);
// FixDiagGConst or, for FULLC, gConst from -CovDet(inverse), as HTK's
// FixGConsts.
void fix_mix_gconst(MixPdf& mp);

// The object that holds a Gaussian's covariance: its variance vector or,
// for FULLC, its inverse covariance matrix (the key for tying).
inline const void* cov_key(const MixPdf& mp) {
  return mp.ckind == CovKind::Full ? static_cast<const void*>(mp.inv.get())
                                   : static_cast<const void*>(mp.var.get());
}

// fix_mix_gconst for every Gaussian of the set used with weight > MINMIX
// (HTK's FixAllGConsts), each once.
void fix_all_mix_gconsts(HmmSet& hs);

// HTK's OutP for a state: one stream without weights -> the stream's
// value; else the weighted sum over streams. A stream with one mixture
// is its Gaussian; more mixtures are log-added with log weights (weights
// at or below MINMIX skipped). x is the whole observation vector.
float state_logp(const StateInfo& st, const std::vector<int>& swidth, const float* x);

// Offsets of each stream in the observation vector.
std::vector<int> stream_offsets(const std::vector<int>& swidth);

// Throws HtkError(code, "<where>: bad cov kind ...") unless every Gaussian
// of the model is DIAGC or FULLC, the kinds the trainers here support.
void require_diag_or_full(const HmmDef& hmm, int code, const char* where);

}  // namespace ghtk
