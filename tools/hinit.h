// HInit's driver: load the prototype (and -H macro files), load the
// labelled segments, initialise by segmental k-means, rename (-o), save
// into the output directory (the -H files too), with HTK's trace lines.
#pragma once
#include "hmmdefs/train/segmental_kmeans.h"
#include "htkio/base/report.h"
#include "tools/segment_trainer.h"

namespace ghtk {

// Nothing is written unless everything succeeds.
struct HInitJob : TrainJob {
  SegmentalKMeansOptions opt;
};
void run_hinit(const HInitJob& job, Reporter& rep);

}  // namespace ghtk
