// A labelled stretch of frames, the unit of the simulator's ground truth
// and of the segmentation metrics.
#pragma once
#include <string>
#include <vector>

#include "htkio/labels/label.h"

namespace ghtk::grasp {

// Frames [start, end).
struct Segment {
  int start = 0, end = 0;
  std::string label;
};

constexpr long long kFramePeriod = 100000;  // 100 ns units per frame at 100 Hz

// A label list (times in 100 ns units) as frame segments; labels without
// times are dropped.
std::vector<Segment> to_segments(const LabelList& labels, long long frame_period = kFramePeriod);

// The task's label classes: SIL, GARB, REL, and every other label a grasp.
enum class LabelKind { Silence, Garbage, Release, Grasp };
LabelKind kind_of(const std::string& label);

}  // namespace ghtk::grasp
