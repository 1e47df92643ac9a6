#include "grasp/segment_errors.h"

#include <algorithm>

namespace ghtk::grasp {

namespace {

int overlap(const Segment& a, const Segment& b) {
  return std::max(0, std::min(a.end, b.end) - std::max(a.start, b.start));
}

// Index of the reference segment that `s` overlaps most (-1: none).
int match_of(const Segment& s, const std::vector<Segment>& ref) {
  int best = -1, most = 0;
  for (size_t k = 0; k < ref.size(); ++k)
    if (overlap(s, ref[k]) > most) best = static_cast<int>(k), most = overlap(s, ref[k]);
  return best;
}

}  // namespace

std::vector<ErrorMark> error_marks(const std::vector<Segment>& ref, const std::vector<Segment>& rec) {
  std::vector<int> match(rec.size());
  for (size_t i = 0; i < rec.size(); ++i) match[i] = match_of(rec[i], ref);
  // Reference segments some recognised segment of their own label matches.
  std::vector<bool> found(ref.size(), false);
  for (size_t i = 0; i < rec.size(); ++i)
    if (match[i] >= 0 && rec[i].label == ref[match[i]].label) found[match[i]] = true;
  std::vector<ErrorMark> out;
  for (size_t i = 0; i < rec.size(); ++i) {
    ErrorKind kind = ErrorKind::WrongLabel;
    if (match[i] >= 0 && rec[i].label == ref[match[i]].label) kind = ErrorKind::Bound;
    else if (match[i] >= 0 && found[match[i]]) kind = ErrorKind::Insertion;
    for (const Segment& r : ref)
      if (r.label != rec[i].label && overlap(r, rec[i]) > 0)
        out.push_back({std::max(r.start, rec[i].start), std::min(r.end, rec[i].end), kind});
  }
  return out;
}

}  // namespace ghtk::grasp
