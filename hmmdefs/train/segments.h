// Labelled training segments, loaded as HCompV, HInit and HRest load them:
// whole data files, or every occurrence of one label (-l) in each file's
// transcription (-I MLFs, -L label dir, -X extension). A segment runs
// from frame (long)(start/period) to frame (long)(end/period) INCLUSIVE
// (HTK's rule: a label ending at 1.0 s on 10 ms frames includes frame
// 100), the end clipped to the last frame of the file.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/labels/label.h"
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
};

// A segment as located in a file: frames first..last inclusive.
struct SegmentSpan {
  int first = 0, last = 0;
  int length() const { return last - first + 1; }
};

// Which located segments a tool keeps.
using SegmentFilter = std::function<bool(const SegmentSpan&)>;

// Stored segments, frames packed row after row.
class SegmentStore {
 public:
  explicit SegmentStore(int dim = 0) : dim_(dim) { offset_.push_back(0); }
  int dim() const { return dim_; }
  int count() const { return static_cast<int>(offset_.size()) - 1; }
  int length(int i) const { return offset_[i + 1] - offset_[i]; }
  int max_length() const;
  int min_length() const;
  // Frame t (0-based) of segment i (0-based).
  const float* frame(int i, int t) const { return &data_[size_t(offset_[i] + t) * dim_]; }
  void add(const float* rows, int frames);

 private:
  int dim_;
  std::vector<float> data_;
  std::vector<int> offset_;
};

// Where segments come from.
struct SegmentSource {
  const Config* config = nullptr;
  const LabelStore* labels = nullptr;  // needed when label is set
  std::string label;                   // "" = whole files
};

// Reads data_file (converted to the configured target kind), checks it
// against `check`, and calls visit(frames, count) for each kept segment,
// in file order. Returns the number of frames visited. Throws the HtkError
// of the parameter or label reader, or check.code on a mismatch.
int visit_segments(const std::string& data_file, const SegmentSource& src,
                   const DataCheck& check, const SegmentFilter& keep,
                   const std::function<void(const float*, int)>& visit);

}  // namespace ghtk
