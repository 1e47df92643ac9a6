#include "grasp/mlf_scoring.h"

#include "htkio/base/strings.h"

namespace ghtk::grasp {

std::vector<Segment> reference_segments(const LabelStore& ref, const std::string& name) {
  return to_segments(ref.load("ref/" + name + ".lab").first());
}

ScoredMlf score_mlf(const LabelStore& ref, const std::string& rec_mlf) {
  LabelStore rec;
  rec.add_mlf(rec_mlf);
  ScoredMlf out;
  for (const std::string& entry : rec.entry_patterns(0)) {
    std::string name = strip_extension(base_name(entry));
    auto hyp = to_segments(rec.load(entry).first());
    out.total.add(score_segmentation(reference_segments(ref, name), hyp));
    out.entries[name] = std::move(hyp);
  }
  return out;
}

}  // namespace ghtk::grasp
