// What the drivers of the single-model trainers (HCompV, HInit, HRest)
// share: the job, loading the model, the labelled training segments of the
// data files (whole files, or every occurrence of one label, -l, in each
// file's transcription: -I MLFs, -L label dir, -X extension) and HTK's
// model profile. A segment runs from frame (long)(start/period) to frame
// (long)(end/period) INCLUSIVE (HTK's rule: a label ending at 1.0 s on
// 10 ms frames includes frame 100), the end clipped to the last frame.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/segment_store.h"
#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "htkio/parm/feature_xform.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

// What the data must look like, and how a tool reports a mismatch.
struct DataCheck {
  ParmKind kind = 0;       // model's parameter kind
  int vec_size = 0;        // model's vector size
  std::string model_file;  // named in the messages
  int code = 2150;         // HCompV 2050, HInit 2150, HRest 2250
  // HCompV checks the size before the kind and prints no kind names;
  // HInit and HRest check the kind first, "file[KIND]".
  bool hcompv_style = false;
  std::vector<int> swidth;  // model's stream widths: frames are put in stream order
};

// A segment as located in a file: frames first..last inclusive.
struct SegmentSpan {
  int first = 0, last = 0;
  int length() const { return last - first + 1; }
};

// Which located segments a tool keeps.
using SegmentFilter = std::function<bool(const SegmentSpan&)>;

// Where segments come from.
struct SegmentSource {
  const Config* config = nullptr;
  const LabelStore* labels = nullptr;  // needed when label is set
  std::string label;                   // "" = whole files
  const FeatureXForm* xform = nullptr; // the model set's input transform
};

// Reads data_file (converted to the configured target kind), checks it
// against `check`, and calls visit(frames, count) for each kept segment,
// in file order. Returns the number of frames visited. Throws the HtkError
// of the parameter or label reader, or check.code on a mismatch.
int visit_segments(const std::string& data_file, const SegmentSource& src,
                   const DataCheck& check, const SegmentFilter& keep,
                   const std::function<void(const float*, int)>& visit);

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

// Loads job.model_file after the -H files (a failure ends in the tool's
// frame "<where>: LoadHMMSet failed", load_code) and checks it is a
// continuous density model with DIAGC or FULLC Gaussians (HtkError `code`
// otherwise, naming `where`).
LoadedModel load_trainer_model(const TrainJob& job, int load_code, int code, const char* where,
                               Reporter& rep);

// The job's segments with at least min_len frames; data checked as HInit
// and HRest do, with their error code.
void load_job_segments(const TrainJob& job, const HmmSet& hs, int code, int min_len,
                       SegmentStore& store, Reporter& rep);

// HTK's PrintHMMProfile block (" States   :   2  3 ... (width)" ...).
std::string hmm_profile(const HmmSet& hs, const HmmDef& hmm);

}  // namespace ghtk
