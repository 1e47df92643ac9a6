#include "grasp/annotation.h"

#include <algorithm>
#include <cmath>

namespace ghtk::grasp {

int shortest_segment(const std::string& label) {
  switch (kind_of(label)) {
    case LabelKind::Silence: return 5;
    case LabelKind::Garbage: return 8;
    case LabelKind::Release:
    case LabelKind::Grasp: break;
  }
  return 12;
}

std::vector<Segment> annotate(const std::vector<Segment>& truth, double sd, Rng& rng) {
  std::vector<Segment> out = truth;
  for (size_t i = 1; i < out.size(); ++i) {
    int mark = truth[i].start + static_cast<int>(std::lround(rng.normal(0.0, sd)));
    int lo = out[i - 1].start + shortest_segment(out[i - 1].label);
    int hi = truth[i].end - shortest_segment(truth[i].label);
    out[i].start = std::max(lo, std::min(hi, mark));
    out[i - 1].end = out[i].start;
  }
  return out;
}

}  // namespace ghtk::grasp
