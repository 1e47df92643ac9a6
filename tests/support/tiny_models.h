// Small model sets and data made in the test, for the engines' in-process
// tests: left-to-right models of one-dimensional Gaussians whose
// re-estimates, alignments and scores can be worked out by hand.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

namespace ghtk::test {

// One 1-dim left-to-right model (USER, diagonal): an emitting state per
// mean, all with variance var, each staying with probability self_loop.
std::string lr_model_text(const std::string& name, const std::vector<float>& means, float var,
                          float self_loop);

// The models loaded as the tools load them (the MMF text goes through a
// file in a temporary directory).
struct TinySet {
  TempDir dir;
  HmmSet hs;
};
std::unique_ptr<TinySet> tiny_set(const std::vector<std::string>& model_texts,
                                  const std::vector<std::string>& names);

// USER observations at 100 Hz, one frame a row.
Observations user_frames(const std::vector<std::vector<float>>& rows);
Observations user_frames_1d(const std::vector<float>& x);

// log N(x; mean, var) in double precision.
double log_gauss(double x, double mean, double var);

}  // namespace ghtk::test
