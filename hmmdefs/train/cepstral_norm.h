// HCompV -c: per-speaker cepstral mean and variance normalisation files
// (HTK 3.4.1's CMV mode). Each data file's speaker is the part of its
// name matched by the '%' of the -k mask; the frames of all files of a
// speaker give its mean and variance (single-precision sums, per file
// then per speaker, as HTK), written to -c dir/SPEAKER (or dir/SUB/SPEAKER
// with a -p mask on the speaker name) as
//   <CEPSNORM> <KIND>  [<NFRAMES> n]  [<MEAN> d ...]  [<VARIANCE> d ...]
// chosen by the -q flags (m, v, mv, nv or nmv).
#pragma once
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/report.h"

namespace ghtk {

struct CmvJob {
  std::vector<std::string> data_files;
  const Config* config = nullptr;
  std::string out_dir;        // -c
  std::string speaker_mask;   // -k
  std::string path_mask;      // -p ("" = none)
  std::string flags = "m";    // -q
};

// Runs the CMV mode; prints HTK's banner. HtkError 2019 for bad -q flags,
// 2039 when a mask does not match, 2011 when a file cannot be written.
void run_hcompv_cmv(const CmvJob& job, Reporter& rep);

}  // namespace ghtk
