// The annotator: marks the label boundaries of a demonstration from its
// video and traces, each a little off where it truly is.
#pragma once
#include <vector>

#include "grasp/rng.h"
#include "grasp/segment.h"

namespace ghtk::grasp {

// Frames the annotator's marks are off by (standard deviation): about one
// video frame at 30 Hz (recipes/grasp/README.md).
constexpr double kAnnotationJitter = 2.5;

// Shortest segment the annotator marks, in frames: no shorter than the
// label's HMM has emitting states (9 for grasps and REL, 5 for GARB, 3 for
// SIL) with a margin.
int shortest_segment(const std::string& label);

// The true labels with every inner boundary moved by the annotator's
// jitter (sd frames), each segment kept at least its shortest length.
std::vector<Segment> annotate(const std::vector<Segment>& truth, double sd, Rng& rng);

}  // namespace ghtk::grasp
