// HHEd's driver: load the model set, run the edit script on it, save the
// edited set (-w one MMF, -M directory, -B binary), with HTK's traces.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/report.h"

namespace ghtk {

struct HHEdJob {
  std::string script_file, hmm_list;
  std::vector<std::string> mmf_files;  // -H
  std::string hmm_dir, hmm_ext;        // -d, -x
  std::string out_mmf;                 // -w ("" = none)
  std::string out_dir, out_ext;        // -M, -o
  bool binary = false;                 // -B
};

void run_hhed(const HHEdJob& job, const Config& cfg, Reporter& rep);

}  // namespace ghtk
