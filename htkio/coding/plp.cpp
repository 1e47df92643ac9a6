#include "htkio/coding/plp.h"

#include <cmath>

#include "htkio/coding/htk_math.h"
#include "htkio/coding/lpc.h"

namespace ghtk {

PlpAnalysis::PlpAnalysis(const std::vector<float>& centres, int num_chans, int lpc_order,
                         int num_ceps, float compress)
    : num_chans_(num_chans), order_(lpc_order), num_ceps_(num_ceps), compress_(compress),
      eql_(num_chans), as_(num_chans + 2), ac_(lpc_order + 1), lp_(lpc_order + 1),
      scratch_(lpc_order + 1) {
  for (int i = 0; i < num_chans; ++i) {
    const float hz = float(700 * (std::exp(double(centres[i] / 1127)) - 1));
    const float fsq = hz * hz;
    const float fsub = float(fsq / (fsq + 1.6e5));
    eql_[i] = float(fsub * fsub * ((fsq + 1.44e6) / (fsq + 9.61e6)));
  }
  const int n_auto = lpc_order + 1, n_freq = num_chans + 2;
  const double base = kHtkPi / double(n_freq - 1);
  idft_.resize(size_t(n_auto) * n_freq);
  for (int i = 0; i < n_auto; ++i) {
    double* row = &idft_[size_t(i) * n_freq];
    row[0] = 1.0;
    for (int j = 1; j < n_freq - 1; ++j) row[j] = 2.0 * std::cos(base * double(i) * double(j));
    row[n_freq - 1] = std::cos(base * double(i) * double(n_freq - 1));
  }
}

void PlpAnalysis::apply(float* fbank, float* c, float* gain) {
  const int n_freq = num_chans_ + 2, n_auto = order_ + 1;
  for (int i = 0; i < num_chans_; ++i) {
    if (fbank[i] < 1.0f) fbank[i] = 1.0f;
    as_[i + 1] = float(std::pow(double(fbank[i] * eql_[i]), double(compress_)));
  }
  as_[0] = as_[1];
  as_[n_freq - 1] = as_[n_freq - 2];
  // Autocorrelations r[0..order] by the inverse DFT of the spectrum.
  for (int i = 0; i < n_auto; ++i) {
    const double* row = &idft_[size_t(i) * n_freq];
    double acc = row[0] * double(as_[0]);
    for (int j = 1; j < n_freq; ++j) acc += row[j] * double(as_[j]);
    ac_[i] = float(acc / double(2.0 * (n_freq - 1)));
  }
  const float lpc_gain = durbin(ac_.data(), order_, lp_.data(), nullptr, scratch_.data());
  lpc_to_cepstrum(lp_.data(), c, num_ceps_);
  *gain = float(-std::log(1.0 / double(lpc_gain)));
}

}  // namespace ghtk
