// HLStats' driver: read the label list (an HMM list), gather statistics
// over label files and MLFs (every immediate entry of an MLF named as an
// input), print HTK 3.4.1's tables and write the bigram (-b) and the
// covering list (-l).
#pragma once
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "transcription/statistics/bigram_estimate.h"
#include "transcription/statistics/label_stats.h"

namespace ghtk {

struct HLStatsJob {
  LabelStatsOptions stats;
  BigramOptions bigram;
  LabelOptions labels;
  std::string bigram_file;  // -b ("" = none)
  bool backoff = false;     // -o
  bool durations = false;   // -d
  int logical_limit = -1;   // -c N (-1 = off)
  int physical_limit = -1;  // -p N (-1 = off)
  std::string list_file;    // -l ("" = none)
  std::vector<std::string> mlfs;  // -I
  std::string label_list;
  std::vector<std::string> label_files;
};

void run_hlstats(const HLStatsJob& job, Reporter& rep);

}  // namespace ghtk
