// HCompV's driver: the global mean and variance of the training data
// (whole files or the segments of one label) copied into every Gaussian of
// a prototype (the means only with -m), and optionally the variance floor
// macro file "vFloors" (~v varFloorN = f x the global variance); or, with
// -c, per-speaker cepstral mean and variance normalisation files.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "tools/segment_trainer.h"

namespace ghtk {

struct HCompVJob : TrainJob {
  bool update_means = false;            // -m
  float min_var = 0.0f;                 // -v
  float floor_scale = 0.0f;             // -f (0: no vFloors file)
};
// The whole tool (without -c). Nothing is written unless it succeeds.
void run_hcompv(const HCompVJob& job, Reporter& rep);

struct CmvJob {
  std::vector<std::string> data_files;
  const Config* config = nullptr;
  std::string out_dir;        // -c
  std::string speaker_mask;   // -k: the part matched by '%' names the speaker
  std::string path_mask;      // -p ("" = none): dir/SUB/SPEAKER
  std::string flags = "m";    // -q
};
// The CMV mode; prints HTK's banner. HtkError 2019 for bad -q flags,
// 2039 when a mask does not match, 2011 when a file cannot be written.
void run_hcompv_cmv(const CmvJob& job, Reporter& rep);

}  // namespace ghtk
