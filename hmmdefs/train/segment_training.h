// What HCompV, HInit and HRest share around their estimators: the -u
// update flags, the variance floors (~v "varFloorN" or a constant), the
// use counts that tell a tied (shared) variance from a private one, the
// model profile printed with -T, and loading the training segments.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/train/segment_outp.h"
#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/train/segments.h"
#include "htkio/base/config.h"
#include "htkio/labels/label.h"
#include "htkio/base/report.h"

namespace ghtk {

// The inputs of every single-model trainer's run.
struct TrainJob {
  std::string model_file;               // prototype or model, e.g. proto/lr9
  std::vector<std::string> mmf_files;   // -H
  std::vector<std::string> data_files;
  const Config* config = nullptr;
  const LabelStore* labels = nullptr;
  std::string label;                    // -l ("" = whole files)
  std::string out_dir;                  // -M ("" = current directory)
  std::string out_name;                 // -o (HCompV, HInit)
  bool binary = false;                  // -B
};

// A loaded single-model set and its model.
struct LoadedModel {
  HmmSet hs;
  HmmDef* hmm = nullptr;
  MmfConfig mcfg;
};

// Loads job.model_file after the -H files and checks it is a continuous
// density model with DIAGC or FULLC Gaussians (HtkError `code` otherwise,
// naming `where`).
LoadedModel load_trainer_model(const TrainJob& job, int code, const char* where, Reporter& rep);

// The job's segments with at least min_len frames; data checked as HInit
// and HRest do, with their error code.
void load_job_segments(const TrainJob& job, const HmmSet& hs, int code, int min_len,
                       SegmentStore& store);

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

// HTK's PrintHMMProfile block (" States   :   2  3 ... (width)" ...).
std::string hmm_profile(const HmmSet& hs, const HmmDef& hmm);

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

// HInit/HCompV -o: the model (and its logical name) takes a new name,
// which also names its output file.
void rename_hmm(HmmSet& hs, HmmDef& hmm, const std::string& name);

}  // namespace ghtk
