#include "htkio/coding/fft.h"

#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/coding/htk_math.h"

namespace ghtk {

namespace {

// HSigP's trigonometric recurrence: w_0 = 1, w_{m+1} = w_m (1 + wp) with
// wp = (-2 sin^2(theta/2), sin(theta)), in double, as HTK runs it; count
// values (real parts to wr, imaginary to wi).
void append_rotations(double theta, int count, std::vector<double>& wr_out,
                      std::vector<double>& wi_out) {
  const double x = std::sin(0.5 * theta);
  const double wpr = -2.0 * x * x, wpi = std::sin(theta);
  double wr = 1.0, wi = 0.0;
  for (int m = 0; m < count; ++m) {
    wr_out.push_back(wr);
    wi_out.push_back(wi);
    const double wx = wr;
    wr = wr * wpr - wi * wpi + wr;
    wi = wi * wpr + wx * wpi + wi;
  }
}

}  // namespace

RealFft::RealFft(int n) : n_(n) {
  if (n < 4 || (n & (n - 1)) != 0) raise(5321, strf("RealFft: size %d is not a power of two", n));
  // HTK's bit reversal over 1-based floats s[1..n], as index pairs.
  for (int ii = 1, j = 1; ii <= n / 2; ++ii) {
    const int i = 2 * ii - 1;
    if (j > i) swaps_.emplace_back(i - 1, j - 1);
    int m = n / 2;
    while (m >= 2 && j > m) {
      j -= m;
      m /= 2;
    }
    j += m;
  }
  for (int limit = 2; limit < n; limit *= 2) append_rotations(kHtkTwoPi / limit, limit / 2, wr_, wi_);
  // Realft unpacks with the rotations by pi/(n/2) from the first on.
  append_rotations(kHtkPi / (n / 2), n / 4, real_wr_, real_wi_);
  real_wr_.erase(real_wr_.begin());
  real_wi_.erase(real_wi_.begin());
}

void RealFft::transform(float* x) const {
  const int n = n_;
  for (const auto& [i, j] : swaps_) {
    std::swap(x[i], x[j]);
    std::swap(x[i + 1], x[j + 1]);
  }
  // Butterflies; s is HTK's 1-based view.
  float* s = x - 1;
  size_t w = 0;
  for (int limit = 2; limit < n; limit *= 2) {
    const int inc = 2 * limit;
    for (int ii = 1; ii <= limit / 2; ++ii, ++w) {
      const double wr = wr_[w], wi = wi_[w];
      const int m = 2 * ii - 1;
      const int last = m + (n - m) / inc * inc;
      for (int i = m; i <= last; i += inc) {
        const int j = i + limit;
        const double xre = wr * s[j] - wi * s[j + 1];
        const double xri = wr * s[j + 1] + wi * s[j];
        s[j] = float(s[i] - xre);
        s[j + 1] = float(s[i + 1] - xri);
        s[i] = float(s[i] + xre);
        s[i + 1] = float(s[i + 1] + xri);
      }
    }
  }
  const int half = n / 2;
  for (int i = 2; i <= half / 2; ++i) {
    const int i1 = i + i - 1, i2 = i1 + 1, i3 = half + half + 3 - i2, i4 = i3 + 1;
    const double wrs = real_wr_[i - 2], wis = real_wi_[i - 2];
    const double xr1 = float(s[i1] + s[i3]) / 2.0, xi1 = float(s[i2] - s[i4]) / 2.0;
    const double xr2 = float(s[i2] + s[i4]) / 2.0, xi2 = float(s[i3] - s[i1]) / 2.0;
    s[i1] = float(xr1 + wrs * xr2 - wis * xi2);
    s[i2] = float(xi1 + wrs * xi2 + wis * xr2);
    s[i3] = float(xr1 - wrs * xr2 + wis * xi2);
    s[i4] = float(-xi1 + wrs * xi2 + wis * xr2);
  }
  const float xr1 = s[1];
  s[1] = float(double(xr1) + s[2]);
  s[2] = 0.0f;
}

}  // namespace ghtk
