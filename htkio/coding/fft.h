// HTK's real FFT (HSigP's Realft over its complex FFT): the same butterflies
// in double with every stored value rounded to float, the same recurrences
// for the twiddle factors, so the spectrum is HTK's to the bit. The
// twiddles and the bit-reversal swaps are computed once per size.
#pragma once
#include <utility>
#include <vector>

namespace ghtk {

class RealFft {
 public:
  // n: the number of real points, a power of two >= 4.
  explicit RealFft(int n);
  int size() const { return n_; }
  // In place on x[0..n): on return x[2k], x[2k+1] are the real and
  // imaginary parts of bin k for k = 0..n/2-1, except that x[1] is 0 (HTK
  // drops the Nyquist term there).
  void transform(float* x) const;

 private:
  int n_;
  std::vector<std::pair<int, int>> swaps_;  // bit reversal, 0-based complex pairs
  std::vector<double> wr_, wi_;             // complex FFT twiddles, stage by stage
  std::vector<double> real_wr_, real_wi_;   // Realft's unpacking twiddles
};

}  // namespace ghtk
