// The coding engines on signals made here: HTK's FFT against a plain DFT,
// filter bank, cepstra, LPC, energy normalisation, framing, and every
// check of CodingOptions (HTK's ValidCodeParms) with its message.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <vector>

#include "htkio/base/log_math.h"
#include "htkio/coding/cepstrum.h"
#include "htkio/coding/coding_options.h"
#include "htkio/coding/energy.h"
#include "htkio/coding/fft.h"
#include "htkio/coding/frame_window.h"
#include "htkio/coding/lpc.h"
#include "htkio/coding/mel_filterbank.h"
#include "htkio/coding/wave_coder.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

CodingOptions options(const std::string& text) {
  Config c;
  c.load_text(text, "cfg");
  return CodingOptions::from_config(c);
}

void expect_check_error(const std::string& cfg, CodingTarget t, int code, const std::string& text,
                        double period = 625.0) {
  const CodingOptions o = options("TARGETRATE = 100000\n" + cfg);
  const HtkError e = expect_htk_error([&] { o.check(t, period); });
  EXPECT_EQ(e.code(), code) << cfg;
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
}

std::vector<float> sine(int n, double freq, double rate, double amp = 8000.0) {
  std::vector<float> s(n);
  for (int i = 0; i < n; ++i) s[i] = float(amp * std::sin(2 * M_PI * freq * i / rate));
  return s;
}

}  // namespace

// HTK's transform is sum x_t e^{+2 pi i k t / n}.
TEST(RealFft, MatchesADiscreteFourierTransform) {
  const int n = 64;
  std::vector<float> x(n);
  for (int i = 0; i < n; ++i) x[i] = float(std::cos(0.3 * i) + 0.5 * std::sin(1.7 * i) + (i % 7));
  std::vector<float> re(n / 2), im(n / 2);
  for (int c = 0; c < n / 2; ++c) {
    re[c] = x[2 * c];
    im[c] = x[2 * c + 1];
  }
  RealFft(n).transform(re.data(), im.data());
  for (int k = 1; k < n / 2; ++k) {
    std::complex<double> sum = 0.0;
    for (int t = 0; t < n; ++t) sum += double(x[t]) * std::polar(1.0, 2 * M_PI * k * t / n);
    EXPECT_NEAR(re[k], sum.real(), 1e-4 * std::abs(sum) + 1e-3) << k;
    EXPECT_NEAR(im[k], sum.imag(), 1e-4 * std::abs(sum) + 1e-3) << k;
  }
  double dc = 0.0;
  for (float v : x) dc += v;
  EXPECT_NEAR(re[0], dc, 1e-3);
  EXPECT_EQ(im[0], 0.0f);  // HTK drops the Nyquist term
  EXPECT_EQ(expect_htk_error([] { RealFft(48); }).code(), 5321);
}

TEST(MelFilterbank, AToneFillsTheChannelsAroundIt) {
  FilterbankSpec fs;
  fs.frame_size = 400;
  fs.sample_period = 625;
  fs.num_chans = 20;
  MelFilterbank fb(fs);
  EXPECT_EQ(fb.fft_size(), 512);
  RealFft fft(512);
  std::vector<float> x = sine(400, 1000.0, 16000.0);
  const std::vector<float> ham = hamming_window(400);
  for (int i = 0; i < 400; ++i) x[i] *= ham[i];
  x.resize(512, 0.0f);
  std::vector<float> re(256), im(256);
  for (int c = 0; c < 256; ++c) {
    re[c] = x[2 * c];
    im[c] = x[2 * c + 1];
  }
  fft.transform(re.data(), im.data());
  std::vector<float> ch(20);
  fb.apply(re.data(), im.data(), ch.data());
  // 1 kHz is 1000 mel; the centres run up to 2840 mel in 21 steps.
  const int peak = int(std::max_element(ch.begin(), ch.end()) - ch.begin());
  const float mel = fb.centres()[peak];
  EXPECT_NEAR(mel, 1000.0, 140.0);
  EXPECT_LT(ch[19], ch[peak] - 5.0f);  // far from the tone: only leakage
  fs.double_fft = true;
  EXPECT_EQ(MelFilterbank(fs).fft_size(), 1024);
}

TEST(Cepstrum, DctOfAFlatSpectrumAndTheLifter) {
  CepstrumDct dct(4, 2);
  const float flat[4] = {2, 2, 2, 2};
  float c[2];
  dct.apply(flat, c);
  EXPECT_NEAR(c[0], 0.0f, 1e-6);
  EXPECT_NEAR(c[1], 0.0f, 1e-6);
  EXPECT_FLOAT_EQ(dct.c0(flat), 8.0f * std::sqrt(0.5f));
  const std::vector<float> w = lifter_window(22, 12);
  EXPECT_FLOAT_EQ(w[10], float(1.0 + 11.0 * std::sin(11 * M_PI / 22)));
  float v[2] = {1.0f, 2.0f};
  apply_lifter(w, v, 2);
  apply_lifter(w, v, 2, true);
  EXPECT_FLOAT_EQ(v[1], 2.0f);
}

TEST(Lpc, DurbinOnAnAr1Autocorrelation) {
  const float r[3] = {1.0f, 0.5f, 0.25f};
  float a[2], k[2], scratch[2];
  const float err = durbin(r, 2, a, k, scratch);
  EXPECT_FLOAT_EQ(k[0], 0.5f);
  EXPECT_NEAR(k[1], 0.0f, 1e-7);
  EXPECT_FLOAT_EQ(a[0], -0.5f);
  EXPECT_FLOAT_EQ(err, 0.75f);
  float c[2];
  lpc_to_cepstrum(a, c, 2);
  EXPECT_FLOAT_EQ(c[0], 0.5f);
  EXPECT_FLOAT_EQ(c[1], 0.125f);  // -(a2 + (1 a1 c1) / 2)
  const float s[4] = {1, 2, 3, 4};
  float rr[3];
  autocorrelate(s, 4, 2, rr);
  EXPECT_EQ(rr[0], 30.0f);
  EXPECT_EQ(rr[1], 20.0f);
  EXPECT_EQ(rr[2], 11.0f);
}

TEST(Energy, LogAndHtkNormalisation) {
  EXPECT_EQ(log_energy(0.0f), LZEROF);
  EXPECT_FLOAT_EQ(log_energy(float(M_E)), 1.0f);
  // Every other value is an energy; max 10, floor 50 dB = 11.51 below.
  float e[6] = {10, 0, 5, 0, -20, 0};
  normalise_log_energy(e, 3, 2, 50.0f, 0.1f);
  EXPECT_FLOAT_EQ(e[0], 1.0f);
  EXPECT_FLOAT_EQ(e[2], 0.5f);
  EXPECT_NEAR(e[4], 1.0 - 0.1 * 50.0 * std::log(10.0) / 10.0, 1e-6);
  EXPECT_EQ(e[1], 0.0f);
}

TEST(WaveCoder, FramesAndDimensions) {
  const CodingOptions o = options("TARGETRATE = 100000\nWINDOWSIZE = 250000\nNUMCHANS = 26\n");
  WaveCoder mfcc(o, {Analysis::Mfcc, true, true}, 625.0);
  EXPECT_EQ(mfcc.frame_size(), 400);
  EXPECT_EQ(mfcc.frame_step(), 160);
  EXPECT_EQ(mfcc.dim(), 14);
  EXPECT_EQ(mfcc.frames(399), 0);
  EXPECT_EQ(mfcc.frames(400), 1);
  EXPECT_EQ(mfcc.frames(16000), 98);
  WaveCoder fbank(o, {Analysis::FBank, false, false}, 625.0);
  EXPECT_EQ(fbank.dim(), 26);
  WaveCoder lpc(o, {Analysis::LpCepstra, true, false}, 1250.0);
  EXPECT_EQ(lpc.frame_size(), 200);
  EXPECT_EQ(lpc.dim(), 13);
  // ENORMALISE: the loudest frame's energy is 1.
  const std::vector<float> s = sine(1600, 440.0, 16000.0);
  std::vector<float> out(size_t(mfcc.frames(s.size())) * mfcc.dim());
  mfcc.code(s.data(), s.size(), out.data());
  float emax = -1e9f;
  for (size_t t = 0; t < out.size() / 14; ++t) emax = std::max(emax, out[t * 14 + 13]);
  EXPECT_EQ(emax, 1.0f);
}

// HTK's FBANK_0 "c0" is the word after its channel vector (see wave_coder).
TEST(WaveCoder, FilterbankC0AsHtkWritesIt) {
  const std::vector<float> s = sine(800, 440.0, 8000.0);
  for (int chans : {20, 23}) {
    const CodingOptions o = options("TARGETRATE = 100000\nNUMCHANS = " + std::to_string(chans) + "\n");
    WaveCoder fb(o, {Analysis::FBank, false, true}, 1250.0);
    std::vector<float> out(size_t(fb.frames(s.size())) * fb.dim());
    fb.code(s.data(), s.size(), out.data());
    int32_t bits;
    std::memcpy(&bits, &out[chans], 4);
    EXPECT_EQ(bits, chans % 2 ? chans + 1 : 0) << chans;
  }
}

TEST(CodingOptions, ReadsTheConfigAndRejectsWhatIsNotImplemented) {
  const CodingOptions o = options("HPARM: NUMCHANS = 26\nUSEPOWER = T\nWARPFREQ = 1.05\n"
                                  "ENORMALISE = F\nCEPSCALE = 2\n");
  EXPECT_EQ(o.num_chans, 26);
  EXPECT_TRUE(o.use_power);
  EXPECT_DOUBLE_EQ(o.warp_freq, 1.05);
  EXPECT_FALSE(o.normalise_energy);
  EXPECT_DOUBLE_EQ(o.cep_scale, 2.0);
  EXPECT_EQ(o.num_ceps, 12);
  for (const char* bad : {"ADDDITHER = 0.5\n", "V1COMPAT = T\n", "USESILDET = T\n"}) {
    const HtkError e = expect_htk_error([&] { options(bad); });
    EXPECT_EQ(e.code(), 6371) << bad;
  }
}

TEST(CodingOptions, HtkChecks) {
  const CodingTarget mfcc{Analysis::Mfcc, false, false};
  expect_check_error("", mfcc, 6371, "src frame rate 0.000000 unlikely", 0.0);
  expect_check_error("TARGETRATE = 500\n", mfcc, 6371, "parm frame rate 500.000000 unlikely");
  expect_check_error("WINDOWSIZE = 20000\n", mfcc, 6371, "window duration");
  expect_check_error("PREEMCOEF = 1.5\n", mfcc, 6371, "preEmph 1.500000 illegal");
  expect_check_error("NUMCHANS = 1\n", mfcc, 6371, "unlikely num channels 1");
  expect_check_error("LOFREQ = 300\n", mfcc, 6371, "bad band-pass filter freqs 300.0 .. -1.0");
  expect_check_error("HIFREQ = 9000\n", mfcc, 6371, "bad band-pass");
  expect_check_error("NUMCEPS = 21\n", mfcc, 6371, "unlikely num cep coef 21");
  expect_check_error("CEPLIFTER = -1\n", mfcc, 6371, "unlikely cep lifter -1");
  expect_check_error("WARPFREQ = 3\n", mfcc, 6371, "unlikely warping factor");
  expect_check_error("WARPFREQ = 1.1\nWARPLCUTOFF = 300\n", mfcc, 6371,
                     "invalid warping cut-off frequencies");
  expect_check_error("LPCORDER = 1\n", {Analysis::Lpc, false, false}, 6371, "unlikely lpc order 1");
  expect_check_error("", {Analysis::Lpc, false, true}, 6321, "cannot have C0 with lpc");
  expect_check_error("LPCORDER = 8\n", {Analysis::LpCepstra, false, false}, 6371,
                     "unlikely num cep coef 12");
  expect_check_error("LPCORDER = 8\n", {Analysis::Plp, false, false}, 6371,
                     "unlikely num cep coef 12");
  expect_check_error("COMPRESSFACT = 1.0\n", {Analysis::Plp, false, false}, 6371,
                     "Compression factor");
  EXPECT_TRUE(options("TARGETRATE = 100000\n").check(mfcc, 625.0).empty());  // the defaults pass
  // PLP on magnitudes: HTK's warning, not an error.
  const std::vector<std::string> w =
      options("TARGETRATE = 100000\n").check({Analysis::Plp, false, false}, 625.0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "ValidCodeParms: Using linear spectrum with PLP");
  EXPECT_TRUE(options("TARGETRATE = 100000\nUSEPOWER = T\n").check({Analysis::Plp, false, false}, 625.0).empty());
}
