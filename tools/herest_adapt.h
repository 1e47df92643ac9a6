// HERest -u a: estimating one adaptation transform per speaker (HTK's
// UpdateSpkrStats loop). Data files are taken in order; the speaker of
// each is the part of its name matched by the -h mask's '%' characters;
// at each change of speaker (and at the end) the transform of the
// speaker just finished is estimated from its statistics and written to
// -K dir as SPEAKER.EXT (KEEPXFORMDISTINCT, HTK's default), or all of
// them to one TMF file (-z name, default "TMF") at the end.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "hmmdefs/train/embedded_trainer.h"
#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"

namespace ghtk {

struct AdaptJob {
  std::vector<std::string> xform_dirs;  // -J dir (in order)
  std::optional<std::string> in_ext;    // -J dir ext
  std::string out_dir;                  // -K dir
  std::optional<std::string> out_ext;   // -K dir ext
  std::string speaker_mask = "*.%%%";   // -h
  std::optional<std::string> tmf;       // -z
  int max_speaker_utts = 0;             // -l (0: all)
  // -a: each speaker's input transform SPEAKER[.ext] (-J's ext) adapts the
  // models (MLLRMEAN) or the observations (CMLLR) the data are aligned
  // with; the statistics are still gathered against the original models.
  bool use_input_xform = false;
};

// Finds macro `name` as HTK's InitXFormScanner: `path` itself if it can be
// opened, else a file of that name in each -J directory in turn.
std::optional<std::string> find_xform_file(const std::vector<std::string>& dirs,
                                           const std::string& name, const std::string& path);

class HmmSet;

// The loop over the data files with their labels; prints HTK's trace
// lines. HtkError 999 as HTK when a file name does not match the mask.
// trainer is the set's trainer (options `train`); with -a a new one is
// made for each speaker's adapted models.
void run_adapt(const AdaptJob& job, HmmSet& hs, EmbeddedTrainer& trainer,
               const EmbeddedTrainerOptions& train, const std::vector<std::string>& files,
               const LabelStore& labels, const Config& cfg, bool binary, Reporter& r);

}  // namespace ghtk
