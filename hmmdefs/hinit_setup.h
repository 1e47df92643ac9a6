// What HCompV, HInit and HRest share around their estimators: the -u
// update flags, the variance floors (~v "varFloorN" or a constant), the
// use counts that tell a tied (shared) variance from a private one, the
// model profile printed with -T, and loading the training segments.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/hmmset.h"
#include "hmmdefs/mmf.h"
#include "hmmdefs/segments.h"
#include "htkio/config.h"
#include "htkio/label.h"
#include "htkio/report.h"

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
// density model with diagonal covariances (HtkError `code` otherwise,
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

// How many distinct Gaussians refer to each variance vector: a variance
// used more than once is tied, and its update skips the mean correction.
std::unordered_map<const ParamVec*, int> variance_uses(const HmmSet& hs);

// HTK's PrintHMMProfile block (" States   :   2  3 ... (width)" ...).
std::string hmm_profile(const HmmSet& hs, const HmmDef& hmm);

// HInit/HCompV -o: the model (and its logical name) takes a new name,
// which also names its output file.
void rename_hmm(HmmSet& hs, HmmDef& hmm, const std::string& name);

}  // namespace ghtk
