#include "htkio/coding/cepstrum.h"

#include <cmath>

#include "htkio/coding/htk_math.h"

namespace ghtk {

CepstrumDct::CepstrumDct(int num_chans, int num_ceps)
    : num_chans_(num_chans), num_ceps_(num_ceps), norm_(float(std::sqrt(2.0 / float(num_chans)))) {
  const float pi_factor = float(kHtkPi / float(num_chans));
  cos_.resize(size_t(num_chans) * num_ceps);
  for (int j = 1; j <= num_ceps; ++j) {
    const float x = float(j) * pi_factor;
    for (int k = 1; k <= num_chans; ++k) cos_[size_t(k - 1) * num_ceps + (j - 1)] = std::cos(x * (k - 0.5));
  }
}

void CepstrumDct::apply(const float* fbank, float* c) const {
  const int n = num_ceps_;
  for (int j = 0; j < n; ++j) c[j] = 0.0f;
  for (int k = 0; k < num_chans_; ++k) {
    const double f = fbank[k];
    const double* row = &cos_[size_t(k) * n];
    for (int j = 0; j < n; ++j) c[j] = float(c[j] + f * row[j]);
  }
  for (int j = 0; j < n; ++j) c[j] *= norm_;
}

float CepstrumDct::c0(const float* fbank) const {
  float sum = 0.0f;
  for (int k = 0; k < num_chans_; ++k) sum += fbank[k];
  return sum * norm_;
}

std::vector<float> lifter_window(int lifter, int count) {
  std::vector<float> w(count);
  const float a = float(kHtkPi / lifter), half = float(lifter / 2.0);
  for (int i = 1; i <= count; ++i) w[i - 1] = float(1.0 + half * std::sin(double(i * a)));
  return w;
}

void apply_lifter(const std::vector<float>& w, float* c, int count, bool undo) {
  for (int i = 0; i < count; ++i) undo ? c[i] /= w[i] : c[i] *= w[i];
}

}  // namespace ghtk
