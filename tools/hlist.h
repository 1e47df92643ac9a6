// HList's listing of parameter and waveform files, laid out as HTK 3.4.1
// prints it (headings, bars, observation structure, samples).
#pragma once
#include <string>

#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/vq/vq_codebook.h"

namespace ghtk {

struct ListOptions {
  bool source_header = false;   // -h
  bool target_header = false;   // -t
  bool structure = false;       // -o
  bool print_data = true;       // cleared by -z
  bool raw = false;             // -r: values only, "%e " each, stream 1
  bool force_discrete = false;  // -d
  long start = -1;              // -s (first sample), -1 = unset
  long end = -1;                // -e (last sample, inclusive), -1 = unset
  int streams = 1;              // -n
  int items = 10;               // -i
  std::string format;           // -F / SOURCEFORMAT ("" = HTK)
  const VqCodebook* codebook = nullptr;  // VQTABLE, for a _V target
};

// Lists one file (an extended name is allowed) and the closing "END" bar.
// cfg is the tool's configuration (TARGETKIND etc. apply).
void list_file(const std::string& file, const ListOptions& opt, const Config& cfg,
               Reporter& out);

}  // namespace ghtk
