// HCopy's work: copy parameter (or waveform) files with conversion to the
// target kind, time segments, concatenation and label handling, as HTK
// 3.4.1's HCopy does.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "htkio/parm/feature_xform.h"
#include "htkio/parm/parm.h"
#include "htkio/vq/vq_codebook.h"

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

// One group "src1 [+ src2 ...] tgt", and what copying it makes.
struct CopyGroup {
  std::vector<std::string> sources;
  std::string target;
  std::vector<Transcription> labels;  // each source's, looked up in order
  Observations out;          // the joined, converted, chopped data
  Transcription trans;       // its labels (when label output is wanted)
  bool have_trans = false;
  std::string bytes;         // the target file's contents
  std::string log;           // trace lines and warnings, printed in order
};

class Copier {
 public:
  Copier(const CopyOptions& opt, const Config& cfg, Reporter& rep);
  ~Copier();
  // Copies the groups in order; with threads > 1 the groups after the first
  // are read and coded on that many threads (labels are looked up, targets
  // written and traces printed in order, so the output is the same). Throws
  // HtkError on the first failure; the groups before it are written, its
  // target is not.
  void copy(std::vector<CopyGroup> groups, int threads = 1);
  // Writes the -i MLF (if any).
  void finish();

 private:
  ParmSource read_source(const std::string& src, bool first) const;
  void label_segment(const Transcription& t, const std::string& src, double& start,
                     double& end, Reporter& rep) const;
  void open_source(CopyGroup& g, size_t i, double& offset, Reporter& rep) const;
  void load_labels(CopyGroup& g) const;
  void observe(CopyGroup& g) const;
  void make(CopyGroup& g) const;
  HtkError& save_error(HtkError& e, const CopyGroup& g) const;
  void save(CopyGroup& g);

  CopyOptions opt_;
  Config cfg_;
  Reporter& rep_;
  std::optional<FeatureXForm> xform_;  // MATTRANFN's, applied to every frame
  ParmKind tgt_kind_ = ANON;  // HCopy's tgtPK: config, then the first group's kind
  std::unique_ptr<LabelStore> store_;
  std::unique_ptr<MlfWriter> mlf_;
  LabelOptions label_opts_;
  VqCodebook codebook_;       // VQTABLE, for a _V target
  bool save_as_vq_ = false;   // SAVEASVQ: write the symbols as DISCRETE
  int num_streams_ = 1;       // NSTREAMS: the streams of its observations
};

}  // namespace ghtk
