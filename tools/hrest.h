// HRest's driver: load the model (and -H macro files), load the
// labelled segments, re-estimate by Baum-Welch, save, with HTK's trace
// lines.
#pragma once
#include "hmmdefs/train/segment_baum_welch.h"
#include "htkio/base/report.h"
#include "tools/segment_trainer.h"

namespace ghtk {

struct HRestJob : TrainJob {
  SegmentBaumWelchOptions opt;
};
// The whole tool, as HRest's main. Nothing is written unless it succeeds.
void run_hrest(const HRestJob& job, Reporter& rep);

}  // namespace ghtk
