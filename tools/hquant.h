// HQuant's driver: load the training vectors (whole files, or the
// segments of one label), split them into streams, build one codebook per
// stream and write the VQ table, as HTK 3.4.1's HQuant does.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/train/codebook_builder.h"
#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"

namespace ghtk {

constexpr int kHQuantMaxStreams = 5;   // HTK's SMAX: streams are 1..5
constexpr int kHQuantDefaultSize = 256;

struct HQuantJob {
  std::string vq_file;
  std::vector<std::string> data_files;
  const Config* config = nullptr;
  const LabelStore* labels = nullptr;  // needed with a segment label
  std::string label;                   // -l ("" = whole files)
  CodebookSpec spec;                   // -t -d -f -g, HTRAIN settings
  int num_streams = 0;                 // -s / the highest -w stream (0: 1)
  // Per stream 1..5 (index 0 unused): -n sizes and -w widths (0 = unset).
  std::vector<int> sizes = std::vector<int>(kHQuantMaxStreams + 1, kHQuantDefaultSize);
  std::vector<int> widths = std::vector<int>(kHQuantMaxStreams + 1, 0);
  bool widths_set = false;             // any -w given
};

// The whole tool; the table is written only when every stream is built.
// HtkErrors as HTK: 2530 bad stream widths, 2531 data unlike the first
// file, 2550 a file that cannot be read, the clustering's 7120 / 7172.
void run_hquant(const HQuantJob& job, Reporter& rep);

}  // namespace ghtk
