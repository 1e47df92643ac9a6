// Coding a waveform into parameter frames as HParm does for a waveform
// source: frames of WINDOWSIZE every TARGETRATE (both truncated to whole
// samples), each zero-meaned (ZMEANSOURCE), its raw energy taken,
// pre-emphasised, Hamming windowed, then analysed (LPC family via the
// autocorrelation, or FFT -> mel filter bank -> FBANK/MELSPEC/MFCC/PLP),
// with c0 and log energy appended; ENORMALISE then runs over the whole
// file. Everything per configuration (windows, filters, DCT, FFT twiddles)
// is built in the constructor; code() does not allocate per frame.
#pragma once
#include <memory>
#include <vector>

#include "htkio/coding/cepstrum.h"
#include "htkio/coding/coding_options.h"
#include "htkio/coding/fft.h"
#include "htkio/coding/mel_filterbank.h"
#include "htkio/coding/plp.h"

namespace ghtk {

class WaveCoder {
 public:
  // Checks the options as HTK does (CodingOptions::check) for a source of
  // sample_period (100 ns, HTK's double value).
  WaveCoder(const CodingOptions& opt, const CodingTarget& target, double sample_period);
  ~WaveCoder();

  int frame_size() const { return frame_size_; }  // samples per window
  int frame_step() const { return frame_step_; }  // samples per frame period
  int dim() const { return dim_; }                // values per frame
  // HTK's warnings about the configuration (CodingOptions::check).
  const std::vector<std::string>& warnings() const { return warnings_; }
  // HTK's frame count for n samples: windows that fit whole.
  long frames(size_t n_samples) const;
  // Codes samples[0..n) into frames(n) rows of dim() floats at out.
  void code(const float* samples, size_t n, float* out);

 private:
  int analyse(float* s, float* out, float& energy);

  CodingOptions opt_;
  CodingTarget target_;
  std::vector<std::string> warnings_;
  int frame_size_ = 0, frame_step_ = 0, statics_ = 0, dim_ = 0;
  std::vector<float> hamming_, lifter_;
  std::unique_ptr<MelFilterbank> fbank_;
  std::unique_ptr<RealFft> fft_;
  std::unique_ptr<CepstrumDct> dct_;
  std::unique_ptr<PlpAnalysis> plp_;
  // Work space: the frame, FFT buffer, channels, LPC vectors.
  std::vector<float> frame_, spectrum_, chans_, r_, a_, k_, scratch_;
};

}  // namespace ghtk
