// The experiment's tables beside the paper's published figures, as text for
// the terminal and as one HTML page with the figures.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "grasp/figures.h"
#include "grasp/results_text.h"
#include "grasp/segmentation.h"

namespace ghtk::grasp {

// Bernardin et al., word accuracy in %: Table 2 (single-user systems, users
// 1-4), Table 3 (multi-user system tested on users 1-4, and in total).
const std::vector<double>& paper_single_user();
const std::vector<double>& paper_multi_user();
constexpr double kPaperMultiUserTotal = 90.9;

struct AccuracyRow {
  std::string name;              // "u1", "total"
  WordResults ours;
  std::optional<double> paper;   // the published figure, when there is one
};

struct SegmentationRow {
  std::string name;  // "33: angles + tactile + max"
  WordResults words;
  SegmentationScore seg;
};

// The word lattices of a test set: how many, and their sizes.
struct LatticeSummary {
  int lattices = 0;
  long long nodes = 0, arcs = 0;  // summed over the lattices
};

struct Report {
  std::vector<std::pair<std::string, std::string>> run;  // what was run: seed, demonstrations, ...
  std::vector<AccuracyRow> single_user;  // Table 2
  std::vector<AccuracyRow> multi_user;   // Table 3 (the total row last, if any)
  std::vector<SegmentationRow> segmentation;
  std::optional<AccuracyRow> nbest;      // best of the N-best lists (HResults -d N)
  std::optional<LatticeSummary> lattices;
  std::vector<std::pair<std::string, std::string>> demonstrations;  // caption, SVG (a gallery)
  std::vector<std::pair<std::string, std::string>> figures;         // caption, SVG text
};

// Attaches the paper's figures to rows given in user order (the total row,
// named "total", gets the paper's total).
void attach_paper_figures(std::vector<AccuracyRow>& rows, const std::vector<double>& paper,
                          std::optional<double> total);

// Plain-text tables as the recipe prints them.
std::string tables_text(const Report& r);
// The whole report page: what was run, the tables (with the difference to
// the paper), N-best and lattice results, the demonstrations (a chooser
// showing one at a time), then the other figures inline.
std::string report_html(const Report& r);

}  // namespace ghtk::grasp
