// State output log-probabilities in HTK 3.4.1's exact arithmetic, for the
// single-model trainers (HInit, HRest). HTK sums a Gaussian's exponent in
// single precision, frame by frame in dimension order; the trainers'
// segmentations and convergence tests see those rounded values, so
// reproducing HTK's numbers digit for digit needs the same order. (The
// decoders use the vectorised evaluation of likelihood.h.)
#pragma once
#include <vector>

#include "hmmdefs/hmmset.h"

namespace ghtk {

// log N(x; mean, diag var) as HTK's DOutP: float sum from gConst.
float diag_logp(const MixPdf& mp, const float* x);

// HTK's FixDiagGConst: gConst = n log(2 pi) + sum log var, each log
// taken in double, rounded to float and added to a float sum.
void fix_diag_gconst(MixPdf& mp);
// FixDiagGConst for every Gaussian of the set used with weight > MINMIX
// (HTK's FixAllGConsts), each once.
void fix_all_diag_gconsts(HmmSet& hs);

// HTK's OutP for a state: one stream without weights -> the stream's
// value; else the weighted sum over streams. A stream with one mixture
// is its Gaussian; more mixtures are log-added with log weights (weights
// at or below MINMIX skipped). x is the whole observation vector.
float state_logp(const StateInfo& st, const std::vector<int>& swidth, const float* x);

// Offsets of each stream in the observation vector.
std::vector<int> stream_offsets(const std::vector<int>& swidth);

// Throws HtkError(code, "<where>: bad cov kind ...") unless every Gaussian
// of the model is diagonal: the trainers here support DIAGC only.
void require_diagonal(const HmmDef& hmm, int code, const char* where);

}  // namespace ghtk
