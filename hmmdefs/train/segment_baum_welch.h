// HRest: Baum-Welch re-estimation of one HMM on its training segments
// (HTK 3.4.1 HRest). Each iteration runs the forward-backward algorithm
// on every segment (entry and exit states bound the segment), pools the
// occupation-weighted statistics and updates transitions, means,
// variances (floored; tied variances without the mean correction) and
// mixture weights, until the average log probability per segment changes
// by less than epsilon or max_iter is reached. Arithmetic follows HTK's
// (double alphas and betas, single-precision output probabilities and
// accumulators) so the per-iteration values match its log.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/segment_store.h"
#include "hmmdefs/train/segment_training.h"
#include "htkio/base/report.h"

namespace ghtk {

struct SegmentBaumWelchOptions {
  int max_iter = 20;          // -i
  float epsilon = 1.0e-4f;    // -e
  float min_var = 0.0f;       // -v (used when there is no varFloor macro)
  float mix_floor = 0.0f;     // -w f gives f * MINMIX
  int min_seg = 3;            // -m
  bool reject_short = true;   // -t clears it: keep segments shorter than the states
  float v_defunct = 0.0f;     // HREST: VDEFUNCT
  unsigned update = UpMeans | UpVars | UpMixes | UpTrans;  // -u
};

// Re-estimates `hmm` in place. -T 1 prints HTK's per-iteration line.
// HtkError with HRest's codes: 2222 zero occupation or covariance, 2223
// weight floor too large, 2226 no usable example, 2290 weight above 1.
void segment_baum_welch(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs,
                        const SegmentBaumWelchOptions& o, Reporter& rep);

}  // namespace ghtk
