// Perceptual linear prediction as HSigP does it (InitPLP, FBank2ASpec,
// MatrixIDFT, ASpec2LPCep): the linear filter bank weighted by the
// simulated equal-loudness curve and cube-root (COMPRESSFACT) compressed,
// an inverse DFT to autocorrelations, Durbin's recursion, LPC to cepstra,
// and the prediction gain as c0.
#pragma once
#include <vector>

namespace ghtk {

class PlpAnalysis {
 public:
  // centres: the filter bank's mel centre frequencies (channel 1..n first).
  PlpAnalysis(const std::vector<float>& centres, int num_chans, int lpc_order, int num_ceps,
              float compress);
  // fbank (linear, floored at 1 in place as HTK does) -> c[0..num_ceps) and
  // the gain term that _0 holds.
  void apply(float* fbank, float* c, float* gain);

 private:
  int num_chans_, order_, num_ceps_;
  float compress_;
  std::vector<float> eql_;    // equal-loudness weights per channel
  std::vector<double> idft_;  // [order+1][num_chans+2] cosine matrix
  std::vector<float> as_, ac_, lp_, scratch_;
};

}  // namespace ghtk
