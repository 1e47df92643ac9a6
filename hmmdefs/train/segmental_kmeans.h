// HInit: initialisation of one HMM from its labelled segments (HTK 3.4.1
// HInit). A uniform segmentation (each segment cut into equal parts, one
// per emitting state; frames of a state clustered into its mixtures)
// gives the first estimate, then Viterbi segmental k-means iterates:
// align every segment, re-estimate means, variances (floored), mixture
// weights and transitions from the counts, until the average log
// probability changes by less than epsilon or max_iter is reached.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/vector_cluster.h"
#include "hmmdefs/train/segment_store.h"
#include "hmmdefs/train/segment_training.h"
#include "htkio/base/report.h"

namespace ghtk {

struct SegmentalKMeansOptions {
  int max_iter = 20;          // -i
  float epsilon = 1.0e-4f;    // -e
  float min_var = 1.0e-2f;    // -v (used when there is no varFloor macro)
  int min_seg = 3;            // -m
  bool uniform = true;        // -n clears it: start from the model as given
  unsigned update = UpMeans | UpVars | UpMixes | UpTrans;  // -u
  ClusterOptions cluster;     // HTRAIN: MAXCLUSTITER, MINCLUSTSIZE
};

// Runs the estimation on `hmm` (a model of hs) in place. With -T 1
// (rep.trace() & 1) prints HTK's per-iteration lines. HtkError with
// HInit's codes: 2122 segment shorter than the states, 2126 no Viterbi
// path, 2127 a parameter with no frames, 2190 bad transition counts,
// 7120 clustering failure.
void segmental_kmeans(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs,
                      const SegmentalKMeansOptions& o, Reporter& rep);

}  // namespace ghtk
