#include "grasp/segment.h"

namespace ghtk::grasp {

std::vector<Segment> to_segments(const LabelList& labels, long long frame_period) {
  std::vector<Segment> out;
  for (const Label& l : labels.labels) {
    if (l.start < 0 || l.end < 0) continue;
    // HTK rounds label times to frames (HResults, HVite output are exact multiples).
    int s = static_cast<int>((l.start + frame_period / 2) / frame_period);
    int e = static_cast<int>((l.end + frame_period / 2) / frame_period);
    out.push_back({s, e, l.name});
  }
  return out;
}

LabelKind kind_of(const std::string& label) {
  if (label == "SIL") return LabelKind::Silence;
  if (label == "GARB") return LabelKind::Garbage;
  if (label == "REL") return LabelKind::Release;
  return LabelKind::Grasp;
}

}  // namespace ghtk::grasp
