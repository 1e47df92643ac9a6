// What HCompV, HInit and HRest share around their estimators: the -u
// update flags, the variance floors (~v "varFloorN" or a constant), the
// use counts that tell a tied (shared) variance from a private one, and
// the statistics of one model.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/segment_outp.h"

namespace ghtk {

enum UpdateFlag : unsigned { UpMeans = 1, UpVars = 2, UpMixes = 4, UpTrans = 8 };

// Parses an -u argument ("mvwt" letters). Throws HtkError(code,
// "SetuFlags: Unknown update flag c") for any other letter.
unsigned parse_init_update_flags(const std::string& s, int code);

// HTK's SetVFloor: stream s (1-based) gets ~v "varFloor<s>" when the set
// has it (HtkError 7023 on a size mismatch), else min_var in every
// component. Returned 0-based by stream.
std::vector<std::vector<float>> variance_floors(const HmmSet& hs, float min_var);

// How many distinct Gaussians refer to each covariance (see cov_key): a
// covariance used more than once is tied, and its update skips the mean
// correction.
std::unordered_map<const void*, int> variance_uses(const HmmSet& hs);

// Statistics of one parameter vector (or of a stream's mixture weights)
// in HTK's single precision: per-component sums and the occupation.
struct VecAcc {
  std::vector<float> sum;
  float occ = 0.0f;
};

// The statistics of one model, one accumulator per distinct object: a
// tied mean, variance or state gathers the counts of all its users.
class ModelAccs {
 public:
  ModelAccs(HmmDef& hmm, const std::vector<int>& swidth);
  void zero();
  VecAcc& weights(const StreamElem& se) { return wt_[&se]; }
  VecAcc& mean(const ParamVec& v) { return mu_[&v]; }
  // Diagonal: per component; FULLC: the packed lower triangle.
  VecAcc& var(const MixPdf& mp) { return va_[cov_key(mp)]; }
  std::vector<float> tran, occ;  // transition counts N x N, state occupations N

 private:
  std::unordered_map<const StreamElem*, VecAcc> wt_;
  std::unordered_map<const ParamVec*, VecAcc> mu_;
  std::unordered_map<const void*, VecAcc> va_;
};

// Sets the transitions of rows 0..N-2 from counts: p(i,j) = tran(i,j) /
// occ(i), renormalised, stored as logs (LZERO below MINLARG). A row with
// zero occupation raises zero_code with zero_fmt (one %d: the HTK state
// number); with sum_code != 0 a row whose ratios do not sum to 1 within
// 0.001 raises it (HInit's check).
void set_transitions(TransMat& tr, const ModelAccs& acc, int zero_code, const char* zero_fmt,
                     int sum_code);

}  // namespace ghtk
