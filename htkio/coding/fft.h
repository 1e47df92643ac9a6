// HTK's real FFT (HSigP's Realft over its complex FFT): the same butterflies
// in double with every stored value rounded to float, the same recurrences
// for the twiddle factors, so the spectrum is HTK's to the bit. The
// twiddles and the bit-reversal swaps are computed once per size. The data
// are held split (real and imaginary parts apart), which lets the
// butterflies of a stage, independent of each other, run side by side;
// every value is computed by the same operations as HTK's.
#pragma once
#include <utility>
#include <vector>

namespace ghtk {

class RealFft {
 public:
  // n: the number of real points, a power of two >= 4.
  explicit RealFft(int n);
  int size() const { return n_; }
  // In place on n/2 complex values: on entry re[c] = x[2c], im[c] = x[2c+1]
  // for the real signal x[0..n); on return re[k], im[k] are bin k for
  // k = 0..n/2-1, except that im[0] is 0 (HTK drops the Nyquist term there).
  // HTK's transform is sum_t x_t e^{+2 pi i k t / n}.
  void transform(float* re, float* im) const;

 private:
  int n_;
  std::vector<std::pair<int, int>> swaps_;  // bit reversal of the complex values
  std::vector<double> wr_, wi_;             // complex FFT twiddles, stage by stage
  std::vector<double> real_wr_, real_wi_;   // Realft's unpacking twiddles
};

}  // namespace ghtk
