// HERest's driver: loads the model set, runs the embedded trainer over the
// data files (on several threads, output in file order) or merges
// accumulator files (-p 0), then writes the accumulators (-p N), the
// statistics (-s) and the re-estimated models, printing HTK's trace lines.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "hmmdefs/train/embedded_trainer.h"
#include "tools/herest_adapt.h"
#include "htkio/base/config.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "htkio/parm/feature_xform.h"

namespace ghtk {

struct HERestJob {
  EmbeddedTrainerOptions train;
  std::string hmm_list;
  std::vector<std::string> mmf_files;  // -H
  std::string hmm_dir, hmm_ext;        // -d, -x
  std::vector<std::string> files;      // data files, or accumulator files with -p 0
  // -r: files are pairs, the first of each aligned (config channel
  // HPARM1), the second accumulated (HPARM2); the models take its kind.
  bool two_data_files = false;
  int parallel = -1;                   // -p N (-1: not parallel mode)
  int threads = 1;                     // -N or NUMTHREADS
  std::vector<std::string> mlfs;       // -I
  std::string label_dir, label_format;  // -L, -G
  std::optional<std::string> label_ext;  // -X
  std::string stats_file;              // -s
  std::string out_dir, out_ext;        // -M, -o
  bool binary = false;                 // -B or HEREST: SAVEBINARY
  AdaptJob adapt;                      // -u a: -J -K -h -z -l
};

// The whole tool. HtkError as HERest; nothing is written unless it succeeds.
void run_herest(const HERestJob& job, const Config& cfg, Reporter& rep);

// The accumulation loop: every data file against its transcription from
// labels, on `threads` threads, HTK's per-utterance trace lines in file
// order. Utterances that cannot be aligned are warned about and skipped;
// returns how many. With two_data_files, files are (align, update) pairs.
// The model set's input transform `xf`, if any, is applied to every file
// (both channels of a pair inherit it, as HTK's HPARM1/HPARM2 do).
int accumulate_files(EmbeddedTrainer& trainer, const std::vector<std::string>& files,
                     const LabelStore& labels, const Config& cfg, int threads, Reporter& rep,
                     bool two_data_files = false, const FeatureXForm* xf = nullptr);

}  // namespace ghtk
