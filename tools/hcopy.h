// HCopy's work: copy parameter (or waveform) files with conversion to the
// target kind, time segments, concatenation and label handling, as HTK
// 3.4.1's HCopy does.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"
#include "htkio/base/report.h"

namespace ghtk {

struct CopyOptions {
  double start = 0.0, end = 0.0;  // -s -e in 100 ns; end 0 = to the end, < 0 = from the end
  double margin = 0.0;            // -m: widen label-based segments by this much
  bool times_set = false;         // -s or -e given
  bool chop = false;              // any of -s -e -m -n -x
  int label_start = 0, label_end = 0;  // -n i [j]: labels i..j (negative: from the end)
  std::string label_name;              // -x s [n]
  int label_rep = 1;
  int aux = 0;                    // -a i: level i labels (0 = primary)
  bool labels = false;            // label output wanted (-i -l -L -X -I -G -P -x)
  std::string label_dir, label_ext = "lab", out_label_dir, out_mlf;
  std::string label_format, out_label_format;  // -G -P
  std::vector<std::string> mlfs;  // -I
  std::string source_format;      // -F (or SOURCEFORMAT), "" = HTK
  int trace = 0;
  int trace_width = 70;           // -t
};

// Frames [start, end) of obs in HCopy's sense (ClampStEn then ChopParm):
// start/end are times in 100 ns (end 0 = end of data, negative = relative
// to the end), widened by margin. Updates start/end to the clamped times
// used. Throws HtkError 1030 for a source too short or an empty result.
Observations chop_observations(const Observations& obs, double& start, double& end,
                               double margin, const std::string& name);

class Copier {
 public:
  Copier(const CopyOptions& opt, const Config& cfg, Reporter& rep);
  ~Copier();
  // One group "src1 [+ src2 ...] tgt". Throws HtkError on any failure; the
  // target is written only when everything succeeded.
  void copy(const std::vector<std::string>& sources, const std::string& target);
  // Writes the -i MLF (if any).
  void finish();

 private:
  ParmSource read_source(const std::string& src, bool first);
  void open_source(const std::string& src, bool first);
  void load_labels(const std::string& src);

  CopyOptions opt_;
  Config cfg_;
  Reporter& rep_;
  ParmKind tgt_kind_ = ANON;  // HCopy's tgtPK: config, then the first file's target
  Observations out_;
  double offset_ = 0.0;       // length of the files appended so far
  Transcription trans_, cur_;
  bool have_trans_ = false;
  std::unique_ptr<LabelStore> store_;
  std::unique_ptr<MlfWriter> mlf_;
  LabelOptions label_opts_;
};

}  // namespace ghtk
