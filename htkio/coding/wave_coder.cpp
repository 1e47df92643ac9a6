#include "htkio/coding/wave_coder.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "htkio/coding/energy.h"
#include "htkio/coding/frame_window.h"
#include "htkio/coding/lpc.h"

namespace ghtk {
namespace {

// HTK's "c0" of FBANK_0 and MELSPEC_0 is no coefficient: HParm takes the
// float after its channel vector, which in HTK's heap is the size word of
// the filter bank's next vector (NUMCHANS + 1, an int) when NUMCHANS is odd
// and alignment padding (0) when it is even. We write the same bits.
float filterbank_c0_as_htk(int num_chans) {
  if (num_chans % 2 == 0) return 0.0f;
  const int32_t size_word = num_chans + 1;
  float f;
  std::memcpy(&f, &size_word, sizeof f);
  return f;
}

}  // namespace

WaveCoder::WaveCoder(const CodingOptions& opt, const CodingTarget& target, double period)
    : opt_(opt), target_(target) {
  warnings_ = opt.check(target, period);
  frame_size_ = int(opt.window_size / period);
  frame_step_ = int(opt.target_rate / period);
  const Analysis a = target.analysis;
  if (is_lpc_analysis(a)) {
    statics_ = a == Analysis::LpCepstra ? opt.num_ceps : opt.lpc_order;
    r_.resize(opt.lpc_order + 1);
    a_.resize(opt.lpc_order);
    k_.resize(opt.lpc_order);
    scratch_.resize(opt.lpc_order);
  } else {
    const bool cepstral = a == Analysis::Mfcc || a == Analysis::Plp;
    statics_ = cepstral ? opt.num_ceps : opt.num_chans;
    FilterbankSpec fs;
    fs.frame_size = frame_size_;
    fs.sample_period = long(period);
    fs.num_chans = opt.num_chans;
    fs.lo_freq = float(opt.lo_freq);
    fs.hi_freq = float(opt.hi_freq);
    fs.use_power = opt.use_power;
    fs.take_logs = a != Analysis::Plp && a != Analysis::MelSpec;
    fs.double_fft = opt.double_fft;
    fs.warp = float(opt.warp_freq);
    fs.warp_lower = float(opt.warp_lower_cutoff);
    fs.warp_upper = float(opt.warp_upper_cutoff);
    fbank_ = std::make_unique<MelFilterbank>(fs);
    fft_ = std::make_unique<RealFft>(fbank_->fft_size());
    spectrum_.resize(fbank_->fft_size());
    chans_.resize(opt.num_chans);
    if (a == Analysis::Mfcc) dct_ = std::make_unique<CepstrumDct>(opt.num_chans, opt.num_ceps);
    if (a == Analysis::Plp)
      plp_ = std::make_unique<PlpAnalysis>(fbank_->centres(), opt.num_chans, opt.lpc_order,
                                           opt.num_ceps, float(opt.compress_fact));
  }
  const bool cepstral = a == Analysis::LpCepstra || a == Analysis::Mfcc || a == Analysis::Plp;
  if (cepstral && opt.cep_lifter > 0) lifter_ = lifter_window(opt.cep_lifter, opt.num_ceps);
  if (opt.use_hamming) hamming_ = hamming_window(frame_size_);
  frame_.resize(frame_size_);
  dim_ = statics_ + (target.zeroth ? 1 : 0) + (target.energy ? 1 : 0);
}

WaveCoder::~WaveCoder() = default;

long WaveCoder::frames(size_t n) const {
  if (size_t(frame_size_) > n) return 0;
  return long((n - frame_size_) / size_t(frame_step_)) + 1;
}

// The analysis of one conditioned frame s: writes the statics and c0 (if
// asked) to out, returns how many; energy gets the windowed frame's energy.
int WaveCoder::analyse(float* s, float* out, float& energy) {
  const int n = frame_size_;
  const Analysis a = target_.analysis;
  const int ceps = opt_.num_ceps;
  if (is_lpc_analysis(a)) {
    const int p = opt_.lpc_order;
    autocorrelate(s, n, p, r_.data());
    energy = r_[0];
    durbin(r_.data(), p, a_.data(), a == Analysis::LpRefc ? k_.data() : nullptr, scratch_.data());
    if (a == Analysis::Lpc) std::copy(a_.begin(), a_.end(), out);
    if (a == Analysis::LpRefc) std::copy(k_.begin(), k_.end(), out);
    if (a == Analysis::LpCepstra) {
      lpc_to_cepstrum(a_.data(), out, ceps);
      if (!lifter_.empty()) apply_lifter(lifter_, out, ceps);
    }
    return statics_;
  }
  energy = 0.0f;  // the windowed frame's, when _E takes it rather than the raw one
  if (target_.energy && !opt_.raw_energy)
    for (int k = 0; k < n; ++k) energy += s[k] * s[k];
  // The frame, zero-padded, as the FFT's complex input: even samples are
  // the real parts, odd ones the imaginary parts.
  const int half = fft_->size() / 2;
  float* re = spectrum_.data();
  float* im = re + half;
  for (int c = 0; c < half; ++c) {
    re[c] = 2 * c < n ? s[2 * c] : 0.0f;
    im[c] = 2 * c + 1 < n ? s[2 * c + 1] : 0.0f;
  }
  fft_->transform(re, im);
  fbank_->apply(re, im, chans_.data());
  const float scale = float(opt_.cep_scale);
  int used = statics_;
  if (a == Analysis::FBank || a == Analysis::MelSpec) {
    std::copy(chans_.begin(), chans_.end(), out);
    if (target_.zeroth) out[used++] = filterbank_c0_as_htk(opt_.num_chans);
  } else if (a == Analysis::Mfcc) {
    dct_->apply(chans_.data(), out);
    if (!lifter_.empty()) apply_lifter(lifter_, out, ceps);
    for (int i = 0; i < ceps; ++i) out[i] *= scale;
    if (target_.zeroth) out[used++] = dct_->c0(chans_.data()) * scale;
  } else {
    float gain = 0.0f;
    plp_->apply(chans_.data(), out, &gain);
    if (!lifter_.empty()) apply_lifter(lifter_, out, ceps);
    for (int i = 0; i < ceps; ++i) out[i] *= scale;
    if (target_.zeroth) out[used++] = gain * scale;
  }
  return used;
}

void WaveCoder::code(const float* samples, size_t n_samples, float* out) {
  const long n = frames(n_samples);
  const int size = frame_size_;
  const bool raw = opt_.raw_energy;
  for (long t = 0; t < n; ++t) {
    float* s = frame_.data();
    std::copy(samples + size_t(t) * frame_step_, samples + size_t(t) * frame_step_ + size, s);
    if (opt_.zero_mean_source) zero_mean_frame(s, size);
    float raw_energy = 0.0f;
    if (target_.energy && raw)
      for (int i = 0; i < size; ++i) raw_energy += s[i] * s[i];
    if (opt_.preemphasis > 0.0) pre_emphasise(s, size, float(opt_.preemphasis));
    if (!hamming_.empty())
      for (int i = 0; i < size; ++i) s[i] *= hamming_[i];
    float* row = out + size_t(t) * dim_;
    float energy = 0.0f;
    const int used = analyse(s, row, energy);
    if (target_.energy) row[used] = log_energy(raw ? raw_energy : energy);
  }
  if (target_.energy && opt_.normalise_energy)
    normalise_log_energy(out + dim_ - 1, n, dim_, float(opt_.sil_floor),
                         float(opt_.energy_scale));
}

}  // namespace ghtk
