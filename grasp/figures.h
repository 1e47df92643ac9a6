// SVG pictures of the report: the paper's Figs. 7 and 8 (a demonstration's
// sensor traces above the segmentation bars of the reference and of each
// recogniser, errors marked) and a confusion-matrix heat map.
#pragma once
#include <string>
#include <vector>

#include "grasp/results_text.h"
#include "grasp/segment.h"

namespace ghtk::grasp {

struct SegmentationBar {
  std::string name;  // "reference", "33: angles + tactile + max", ...
  std::vector<Segment> segments;
};

// A demonstration's capture, frame by frame.
struct DemoTraces {
  std::vector<std::vector<float>> angles;   // [frame][joint], rad
  std::vector<std::vector<float>> tactile;  // [frame][sensor], psi
  std::vector<float> maximum;               // [frame], psi: the tactile maximum
};

// One bar per entry (the reference first), time running to the right:
// silence black, grasps red, release green, garbage blue, the grasp names
// written above the bar; under each recogniser's bar its errors against the
// reference (segment_errors.h: misplaced bound amber, insertion orange,
// wrong label magenta); the reference's grasp boundaries as dashed lines;
// a seconds axis below. With traces, the joint angles and the tactile
// sensors (their maximum in black) are drawn above on the same time axis.
std::string segmentation_svg(const std::string& title, const std::vector<SegmentationBar>& bars,
                             const DemoTraces* traces);

// Rows: reference labels (and Ins), columns: recognised labels (and Del).
// Correct cells (the diagonal) shaded green by their share of the row;
// errors (off-diagonal cells, the Del column and the Ins row) on their own
// red scale, by count up to the largest error count; both scales in a
// legend; the count written in every non-empty cell.
std::string confusion_svg(const std::string& title, const Confusion& c);

// Text escaped for XML/HTML character data and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace ghtk::grasp
