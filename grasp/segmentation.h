// The segmentation study of the paper's Figs. 7 and 8: how well a
// recogniser's output cuts a demonstration, beyond the word accuracy.
//
// - frame labelling accuracy: share of reference frames whose recognised
//   label equals the reference label;
// - grasp-start and grasp-end boundary errors: for each reference grasp, the
//   recognised grasp (of any class) overlapping it most; the recognised
//   minus the reference start (end) time, as a mean (negative: too soon)
//   and as a mean absolute difference;
// - grasp-release groups separated by silence: share of reference groups
//   whose following reference silence is at least half covered by a
//   recognised silence;
// - garbage in the gaps: share of the frames of the silences between
//   groups (not the first or last silence of a demonstration) recognised
//   as garbage.
#pragma once
#include <vector>

#include "grasp/segment.h"

namespace ghtk::grasp {

struct SegmentationScore {
  long long frames = 0, frames_correct = 0;
  int grasps = 0;           // reference grasps
  int grasps_matched = 0;   // ... overlapped by a recognised grasp
  long long start_error = 0, end_error = 0;  // |frames|, summed over matched grasps
  long long start_offset = 0, end_offset = 0;  // signed frames (recognised - reference), summed
  int groups = 0;           // reference groups followed by a silence
  int groups_separated = 0;
  long long gap_frames = 0, gap_garbage = 0;  // inner silences, and their frames recognised as GARB

  void add(const SegmentationScore& o);
  double frame_accuracy() const;       // percent
  double start_error_ms() const;       // mean, at 100 Hz
  double end_error_ms() const;
  double start_offset_ms() const;      // mean signed, negative: too soon
  double end_offset_ms() const;
  double separated_percent() const;
  double gap_garbage_percent() const;
};

SegmentationScore score_segmentation(const std::vector<Segment>& ref,
                                     const std::vector<Segment>& rec);

}  // namespace ghtk::grasp
