// Scoring a recognition MLF against the reference MLF, entry by entry, for
// the segmentation study and the figures.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "grasp/segment.h"
#include "grasp/segmentation.h"
#include "htkio/labels/label.h"

namespace ghtk::grasp {

struct ScoredMlf {
  SegmentationScore total;
  // Recognised segments by entry base name ("u1_test_001").
  std::map<std::string, std::vector<Segment>> entries;
};

// The reference segments of a base name ("u1_test_001"), looked up as HTK
// does ("*/u1_test_001.lab" patterns). Throws HtkError 6510 if missing.
std::vector<Segment> reference_segments(const LabelStore& ref, const std::string& name);

// Every entry of rec_mlf scored against ref. Throws HtkError (6510 when an
// entry has no reference, MLF read errors as LabelStore reports them).
ScoredMlf score_mlf(const LabelStore& ref, const std::string& rec_mlf);

}  // namespace ghtk::grasp
