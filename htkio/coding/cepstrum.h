// Cepstra from log filter bank channels (HSigP's FBank2MFCC and FBank2C0)
// and HTK's sinusoidal lifter (WeightCepstrum). The DCT's cosines are
// computed once, with HTK's float arguments, and accumulated as HTK does
// (double products summed into a float), so the results are HTK's.
#pragma once
#include <vector>

namespace ghtk {

class CepstrumDct {
 public:
  CepstrumDct(int num_chans, int num_ceps);
  // c[0..num_ceps) = c_1..c_n from fbank[0..num_chans).
  void apply(const float* fbank, float* c) const;
  // HTK's c0: the sum of the channels times sqrt(2/num_chans).
  float c0(const float* fbank) const;

 private:
  int num_chans_, num_ceps_;
  float norm_;
  std::vector<double> cos_;  // [k][j]: channel-major, so the ceps accumulate side by side
};

// 1 + L/2 sin(pi i / L) for i = 1..count (CEPLIFTER = L > 0).
std::vector<float> lifter_window(int lifter, int count);
// c[i] *= w[i] (or /= to undo it).
void apply_lifter(const std::vector<float>& w, float* c, int count, bool undo = false);

}  // namespace ghtk
