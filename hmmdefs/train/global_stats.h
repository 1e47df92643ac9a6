// HCompV: the global mean and variance of the training data (whole files
// or the segments of one label), copied into every Gaussian of a
// prototype (the means only with -m), and optionally a variance floor
// macro file "vFloors" (~v varFloorN = f x the global variance). As HTK
// 3.4.1 HCompV, the sums are kept in single precision frame by frame, so
// the written values match HTK's to the last printed digit.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// Running single-precision sums over frames of dimension dim: per
// component, or (full) the packed lower triangle of the products.
class GlobalStats {
 public:
  explicit GlobalStats(int dim, bool full = false)
      : dim_(dim), full_(full), sum_(dim, 0.0f), sq_(full ? dim * (dim + 1) / 2 : dim, 0.0f) {}
  void add(const float* x);
  long count() const { return n_; }
  bool full() const { return full_; }
  // mean = sum/n; cov = sq/n - mean mean', diagonal raised to min_var, all
  // in float; cov is the variance vector or the packed lower triangle.
  // HtkError 2021 with fewer than 2 frames.
  void finish(float min_var, std::vector<float>& mean, std::vector<float>& cov) const;

 private:
  int dim_;
  bool full_;
  std::vector<float> sum_, sq_;
  long n_ = 0;
};

// The vFloors text: "~v varFloor1\n<Variance> n\n" and the scaled values
// (" %e" each), one macro per stream.
std::string format_var_floors(const std::vector<float>& var, const std::vector<int>& swidth,
                              float scale);

// The global statistics of a model's data, one GlobalStats per stream of
// its set (full covariance for a stream with any FULLC Gaussian).
class StreamStats {
 public:
  StreamStats(const HmmSet& hs, const HmmDef& hmm);
  // One observation vector (every stream).
  void add(const float* frame);
  long count() const { return stats_.front().count(); }
  // Copies the mean (with update_means) and covariance into every Gaussian
  // of hmm and fixes their gConsts, as HCompV. Returns the variances the
  // vFloors macros scale, stream after stream.
  std::vector<float> apply(HmmDef& hmm, bool update_means, float min_var) const;

 private:
  std::vector<int> swidth_, offset_;
  std::vector<GlobalStats> stats_;
};

}  // namespace ghtk
