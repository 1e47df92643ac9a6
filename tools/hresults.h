// HResults' driver: read the label list, then score each recognised file
// (label files or the entries of recognition MLFs, in order) against its
// reference transcription, and print HTK's reports.
#pragma once
#include <climits>
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "transcription/scoring/scorer.h"

namespace ghtk {

struct HResultsJob {
  ScoringOptions scoring;
  LabelOptions labels;
  LabelFormat ref_format = LabelFormat::HTK;   // -G
  LabelFormat test_format = LabelFormat::HTK;  // -g (else -G)
  long file_limit = INT_MAX;                   // -m / -j
  std::vector<std::string> mlfs;               // -I: reference MLFs
  std::string label_dir;                       // -L
  std::optional<std::string> label_ext;        // -X
  std::string label_list;
  std::vector<std::string> rec_files;          // label files or MLFs
};

void run_hresults(const HResultsJob& job, Reporter& rep);

}  // namespace ghtk
