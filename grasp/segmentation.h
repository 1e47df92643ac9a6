// The segmentation study of the paper's Figs. 7 and 8: how well a
// recogniser's output cuts a demonstration, beyond the word accuracy.
//
// - frame labelling accuracy: share of reference frames whose recognised
//   label equals the reference label;
// - grasp-start and grasp-end boundary errors: for each reference grasp, the
//   recognised grasp (of any class) overlapping it most; absolute
//   differences of the start and of the end times;
// - grasp-release groups separated by silence: share of reference groups
//   whose following reference silence is at least half covered by a
//   recognised silence.
#pragma once
#include <vector>

#include "grasp/segment.h"

namespace ghtk::grasp {

struct SegmentationScore {
  long long frames = 0, frames_correct = 0;
  int grasps = 0;           // reference grasps
  int grasps_matched = 0;   // ... overlapped by a recognised grasp
  long long start_error = 0, end_error = 0;  // frames, summed over matched grasps
  int groups = 0;           // reference groups followed by a silence
  int groups_separated = 0;

  void add(const SegmentationScore& o);
  double frame_accuracy() const;       // percent
  double start_error_ms() const;       // mean, at 100 Hz
  double end_error_ms() const;
  double separated_percent() const;
};

SegmentationScore score_segmentation(const std::vector<Segment>& ref,
                                     const std::vector<Segment>& rec);

}  // namespace ghtk::grasp
