// SVG pictures of the report: the segmentation bars of the paper's Fig. 7
// and a confusion-matrix heat map.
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

// One bar per entry (the reference first), time running to the right:
// silence black, grasps red, release green, garbage blue, the grasp names
// written above the bar; a seconds axis below.
std::string segmentation_svg(const std::string& title, const std::vector<SegmentationBar>& bars);

// Rows: reference labels (and Ins), columns: recognised labels (and Del);
// each cell shaded by its share of the row's reference count, with the
// count written in it.
std::string confusion_svg(const std::string& title, const Confusion& c);

// Text escaped for XML/HTML character data and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace ghtk::grasp
