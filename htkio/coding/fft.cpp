#include "htkio/coding/fft.h"

#include <cmath>

#include "htkio/base/cpu_clones.h"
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
    if (j > i) swaps_.emplace_back((i - 1) / 2, (j - 1) / 2);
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

namespace {

// One butterfly of HTK's FFT: twiddle (wr, wi) on values i and j.
__attribute__((always_inline)) inline void butterfly(float& ri, float& ii, float& rj, float& ij, double wr, double wi) {
  const double xre = wr * rj - wi * ij;
  const double xri = wr * ij + wi * rj;
  rj = float(ri - xre);
  ij = float(ii - xri);
  ri = float(ri + xre);
  ii = float(ii + xri);
}

// The stages of a short span (1 or 2): the loop runs over the blocks, so
// that it is long enough to run in vectors.
template <int Span>
__attribute__((always_inline)) inline void short_stage(float* __restrict re, float* __restrict im, int half, const double* wr,
                 const double* wi) {
  for (int b = 0; b < half; b += 2 * Span)
    for (int t = 0; t < Span; ++t)
      butterfly(re[b + t], im[b + t], re[b + t + Span], im[b + t + Span], wr[t], wi[t]);
}

}  // namespace

// Wider vectors where the processor has them: the same IEEE operations
// (no fused multiply-add), so the same values.
GHTK_CPU_CLONES
void RealFft::transform(float* re, float* im) const {
  const int half = n_ / 2;
  for (const auto& [i, j] : swaps_) {
    std::swap(re[i], re[j]);
    std::swap(im[i], im[j]);
  }
  // Stage by stage, blocks of 2L values, butterflies t and t + L with the
  // t-th twiddle (HTK's loop runs the same butterflies twiddle by twiddle).
  const double* wr = wr_.data();
  const double* wi = wi_.data();
  int span = 1;
  if (span < half) short_stage<1>(re, im, half, wr, wi);
  wr += span, wi += span, span *= 2;
  if (span < half) short_stage<2>(re, im, half, wr, wi);
  wr += span, wi += span, span *= 2;
  for (; span < half; wr += span, wi += span, span *= 2) {
    for (int b = 0; b < half; b += 2 * span) {
      float* __restrict ri = re + b;
      float* __restrict ii = im + b;
      float* __restrict rj = ri + span;
      float* __restrict ij = ii + span;
      for (int t = 0; t < span; ++t) butterfly(ri[t], ii[t], rj[t], ij[t], wr[t], wi[t]);
    }
  }
  // Realft's unpacking of the half-length transform: bins c and half - c.
  for (int c = 1; c < half / 2; ++c) {
    const int d = half - c;
    const double wrs = real_wr_[c - 1], wis = real_wi_[c - 1];
    const double xr1 = float(re[c] + re[d]) / 2.0, xi1 = float(im[c] - im[d]) / 2.0;
    const double xr2 = float(im[c] + im[d]) / 2.0, xi2 = float(re[d] - re[c]) / 2.0;
    re[c] = float(xr1 + wrs * xr2 - wis * xi2);
    im[c] = float(xi1 + wrs * xi2 + wis * xr2);
    re[d] = float(xr1 - wrs * xr2 + wis * xi2);
    im[d] = float(-xi1 + wrs * xi2 + wis * xr2);
  }
  const float xr1 = re[0];
  re[0] = float(double(xr1) + im[0]);
  im[0] = 0.0f;
}

}  // namespace ghtk
