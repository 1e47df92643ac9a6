#include "htkio/coding/mel_filterbank.h"

#include <cmath>

namespace ghtk {
namespace {

// HSigP's Mel(k, fres): the mel frequency of 1-based FFT bin k, in HTK's
// mix of float and double.
float mel_of_bin(int k, float fres) { return float(1127 * std::log(double(1 + (k - 1) * fres))); }

// HSigP's WarpFreq: piecewise-linear VTLN warping of a frequency in Hz.
float warp_frequency(float fcl, float fcu, float freq, float min_freq, float max_freq,
                     float alpha) {
  if (alpha == 1.0f) return freq;
  const float scale = float(1.0 / alpha);
  const float cu = fcu * 2 / (1 + scale), cl = fcl * 2 / (1 + scale);
  const float au = (max_freq - cu * scale) / (max_freq - cu);
  const float al = (cl * scale - min_freq) / (cl - min_freq);
  if (freq > cu) return au * (freq - cu) + scale * cu;
  if (freq < cl) return al * (freq - min_freq) + min_freq;
  return scale * freq;
}

}  // namespace

MelFilterbank::MelFilterbank(const FilterbankSpec& spec) : spec_(spec) {
  while (spec.frame_size > fft_n_) fft_n_ *= 2;
  if (spec.double_fft) fft_n_ *= 2;
  const int nby2 = fft_n_ / 2;
  const float fres = float(1.0e7 / (double(spec.sample_period * fft_n_) * 700.0));
  const int max_chan = spec.num_chans + 1;
  khi_ = nby2;
  float mlo = 0, mhi = mel_of_bin(nby2 + 1, fres);
  if (spec.lo_freq >= 0.0f) {
    mlo = float(1127 * std::log(1 + spec.lo_freq / 700.0));
    klo_ = int(double(spec.lo_freq * float(spec.sample_period)) * 1.0e-7 * fft_n_ + 2.5);
    if (klo_ < 2) klo_ = 2;
  }
  if (spec.hi_freq >= 0.0f) {
    mhi = float(1127 * std::log(1 + spec.hi_freq / 700.0));
    khi_ = int(double(spec.hi_freq * float(spec.sample_period)) * 1.0e-7 * fft_n_ + 0.5);
    if (khi_ > nby2) khi_ = nby2;
  }
  const float ms = mhi - mlo;
  centre_.resize(max_chan);
  for (int chan = 1; chan <= max_chan; ++chan) {
    const float linear = (float(chan) / float(max_chan)) * ms + mlo;
    if (spec.warp == 1.0f) {
      centre_[chan - 1] = linear;
      continue;
    }
    const float min_freq = float(700.0 * (std::exp(mlo / 1127.0) - 1.0));
    const float max_freq = float(700.0 * (std::exp(mhi / 1127.0) - 1.0));
    const float hz = float(700 * (std::exp(linear / 1127.0) - 1.0));
    const float warped =
        warp_frequency(spec.warp_lower, spec.warp_upper, hz, min_freq, max_freq, spec.warp);
    centre_[chan - 1] = float(1127.0 * std::log(1.0 + warped / 700.0));
  }
  // cf(c) is HTK's 1-based centre frequency.
  auto cf = [&](int c) { return centre_[c - 1]; };
  ek_.assign(nby2, 0.0f);
  lo_chan_.assign(nby2, -1);
  lo_wt_.assign(nby2, 0.0f);
  for (int k = 1, chan = 1; k <= nby2; ++k) {
    if (k < klo_ || k > khi_) continue;
    const float melk = mel_of_bin(k, fres);
    while (chan <= max_chan && cf(chan) < melk) ++chan;
    lo_chan_[k - 1] = chan - 1;
  }
  for (int k = klo_; k <= khi_; ++k) {
    const int chan = lo_chan_[k - 1];
    const float melk = mel_of_bin(k, fres);
    lo_wt_[k - 1] = chan > 0 ? (cf(chan + 1) - melk) / (cf(chan + 1) - cf(chan))
                             : (cf(1) - melk) / (cf(1) - mlo);
  }
}

void MelFilterbank::apply(const float* re, const float* im, float* fbank) {
  const int nch = spec_.num_chans;
  // The bins' magnitudes (or powers) first, side by side: a float square
  // root is the double one rounded, as HTK takes it.
  float* ek = ek_.data();
  for (int k = klo_ - 1; k < khi_; ++k) {
    const float p = re[k] * re[k] + im[k] * im[k];
    ek[k] = spec_.use_power ? p : std::sqrt(p);
  }
  for (int c = 0; c < nch; ++c) fbank[c] = 0.0f;
  // fb(c) is HTK's 1-based channel c. A bin adds to its lower channel `bin`
  // and to bin + 1, and bins run up the channels, so the two channels being
  // filled are kept in registers: every channel still sums its terms in
  // HTK's order.
  float* fb = fbank - 1;
  auto store = [&](int c, float v) {
    if (c >= 1 && c <= nch) fb[c] = v;
  };
  int cur = -2;
  float lo_acc = 0.0f, hi_acc = 0.0f;  // channels cur and cur + 1
  for (int k = klo_ - 1; k < khi_; ++k) {
    const int bin = lo_chan_[k];
    if (bin != cur) {
      store(cur, lo_acc);
      if (bin == cur + 1) {
        lo_acc = hi_acc;
      } else {
        store(cur + 1, hi_acc);
        lo_acc = 0.0f;
      }
      hi_acc = 0.0f;
      cur = bin;
    }
    const float lo = lo_wt_[k] * ek[k];
    lo_acc += lo;
    hi_acc += ek[k] - lo;
  }
  store(cur, lo_acc);
  store(cur + 1, hi_acc);
  if (!spec_.take_logs) return;
  for (int c = 0; c < nch; ++c) fbank[c] = float(std::log(double(fbank[c] < 1.0f ? 1.0f : fbank[c])));
}

}  // namespace ghtk
