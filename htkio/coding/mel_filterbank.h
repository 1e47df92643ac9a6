// HTK's mel filter bank (HSigP's InitFBank and Wave2FBank): triangular
// filters equally spaced on the mel scale between LOFREQ and HIFREQ, each
// FFT bin split between its two neighbouring filters, with HTK's VTLN
// warping of the centre frequencies (WARPFREQ, WARPLCUTOFF, WARPUCUTOFF).
// Built once per configuration; apply() runs per frame with no allocation.
#pragma once
#include <vector>

namespace ghtk {

struct FilterbankSpec {
  int frame_size = 0;       // samples per frame
  long sample_period = 0;   // 100 ns, truncated to an integer as HTK does
  int num_chans = 20;
  float lo_freq = -1.0f, hi_freq = -1.0f;  // Hz, < 0 = no cut-off
  bool use_power = false;   // |X|^2 rather than |X|
  bool take_logs = true;    // log channels (floored at 1), as FBANK/MFCC
  bool double_fft = false;
  float warp = 1.0f, warp_lower = 0.0f, warp_upper = 0.0f;
};

class MelFilterbank {
 public:
  explicit MelFilterbank(const FilterbankSpec& spec);
  int fft_size() const { return fft_n_; }
  int num_chans() const { return spec_.num_chans; }
  // The centre frequencies in mel, channels 1..num_chans+1 at [0..num_chans].
  const std::vector<float>& centres() const { return centre_; }
  // The channels from a spectrum as RealFft leaves it (bin k: re[k], im[k]).
  void apply(const float* re, const float* im, float* fbank);

 private:
  FilterbankSpec spec_;
  int fft_n_ = 2;
  int klo_ = 2, khi_ = 0;          // 1-based FFT bins used
  std::vector<float> centre_;
  std::vector<int> lo_chan_;       // per 1-based bin (index k-1): lower channel, -1 unused
  std::vector<float> lo_wt_;       // per bin: weight of the lower channel
  std::vector<float> ek_;          // work space: the bins' magnitudes
};

}  // namespace ghtk
