// Where a recognised segmentation goes wrong, for marking the errors in the
// Fig. 7/8 panels: every stretch of frames whose recognised label is not
// the reference's, classified by the recognised segment it belongs to.
#pragma once
#include <vector>

#include "grasp/segment.h"

namespace ghtk::grasp {

enum class ErrorKind {
  Bound,      // a correctly labelled segment running over its reference's boundary
  Insertion,  // a segment inside a reference segment that is also recognised
  WrongLabel  // a segment standing for a reference segment of another label
};

struct ErrorMark {
  int start = 0, end = 0;  // frames [start, end)
  ErrorKind kind = ErrorKind::Bound;
};

// Each recognised segment is matched with the reference segment it
// overlaps most. Its frames over reference segments of another label are
// marked: Bound if it carries its match's label, Insertion if another
// recognised segment of that label matches the same reference segment,
// WrongLabel otherwise. Both lists sorted and non-overlapping.
std::vector<ErrorMark> error_marks(const std::vector<Segment>& ref, const std::vector<Segment>& rec);

}  // namespace ghtk::grasp
