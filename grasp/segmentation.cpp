#include "grasp/segmentation.h"

#include <algorithm>
#include <cstdlib>

namespace ghtk::grasp {

namespace {

constexpr double kMsPerFrame = 1000.0 * kFramePeriod / 1e7;

int overlap(const Segment& a, const Segment& b) {
  return std::max(0, std::min(a.end, b.end) - std::max(a.start, b.start));
}

// Frames of `s` covered by recognised segments of the given kind.
int covered(const Segment& s, const std::vector<Segment>& rec, LabelKind kind) {
  int n = 0;
  for (const Segment& r : rec)
    if (kind_of(r.label) == kind) n += overlap(s, r);
  return n;
}

double ratio(double num, double den) { return den > 0 ? num / den : 0.0; }

}  // namespace

void SegmentationScore::add(const SegmentationScore& o) {
  frames += o.frames;
  frames_correct += o.frames_correct;
  grasps += o.grasps;
  grasps_matched += o.grasps_matched;
  start_error += o.start_error;
  end_error += o.end_error;
  start_offset += o.start_offset;
  end_offset += o.end_offset;
  groups += o.groups;
  groups_separated += o.groups_separated;
  gap_frames += o.gap_frames;
  gap_garbage += o.gap_garbage;
}

double SegmentationScore::frame_accuracy() const { return 100.0 * ratio(frames_correct, frames); }
double SegmentationScore::start_error_ms() const { return kMsPerFrame * ratio(start_error, grasps_matched); }
double SegmentationScore::end_error_ms() const { return kMsPerFrame * ratio(end_error, grasps_matched); }
double SegmentationScore::start_offset_ms() const { return kMsPerFrame * ratio(start_offset, grasps_matched); }
double SegmentationScore::end_offset_ms() const { return kMsPerFrame * ratio(end_offset, grasps_matched); }
double SegmentationScore::separated_percent() const { return 100.0 * ratio(groups_separated, groups); }
double SegmentationScore::gap_garbage_percent() const { return 100.0 * ratio(gap_garbage, gap_frames); }

SegmentationScore score_segmentation(const std::vector<Segment>& ref,
                                     const std::vector<Segment>& rec) {
  SegmentationScore s;
  // Frame labelling: both lists are sorted and non-overlapping, so one
  // sweep over the pairs of overlapping segments suffices.
  size_t j = 0;
  for (const Segment& r : ref) {
    s.frames += r.end - r.start;
    while (j < rec.size() && rec[j].end <= r.start) ++j;
    for (size_t k = j; k < rec.size() && rec[k].start < r.end; ++k)
      if (rec[k].label == r.label) s.frames_correct += overlap(r, rec[k]);
  }
  for (size_t i = 1; i + 1 < ref.size(); ++i)
    if (kind_of(ref[i].label) == LabelKind::Silence) {
      s.gap_frames += ref[i].end - ref[i].start;
      s.gap_garbage += covered(ref[i], rec, LabelKind::Garbage);
    }
  for (size_t i = 0; i < ref.size(); ++i) {
    if (kind_of(ref[i].label) != LabelKind::Grasp) continue;
    ++s.grasps;
    const Segment* best = nullptr;
    int best_overlap = 0;
    for (const Segment& r : rec)
      if (kind_of(r.label) == LabelKind::Grasp && overlap(ref[i], r) > best_overlap) {
        best = &r;
        best_overlap = overlap(ref[i], r);
      }
    if (best) {
      ++s.grasps_matched;
      s.start_offset += best->start - ref[i].start;
      s.end_offset += best->end - ref[i].end;
      s.start_error += std::abs(best->start - ref[i].start);
      s.end_error += std::abs(best->end - ref[i].end);
    }
    // The group ends at the next silence.
    for (size_t k = i + 1; k < ref.size(); ++k) {
      LabelKind kind = kind_of(ref[k].label);
      if (kind == LabelKind::Grasp) break;
      if (kind == LabelKind::Silence) {
        ++s.groups;
        if (2 * covered(ref[k], rec, LabelKind::Silence) >= ref[k].end - ref[k].start)
          ++s.groups_separated;
        break;
      }
    }
  }
  return s;
}

}  // namespace ghtk::grasp
