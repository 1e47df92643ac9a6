// Formats HTK refuses, read through libsndfile (FLAC, AIFF, 24-bit, float
// and three-channel WAV): the same 16-bit samples in another container must
// code to HTK's own output for the 16-bit WAV (tests/golden/frontend).
#include <gtest/gtest.h>
#include <sndfile.h>

#include <fstream>
#include <vector>

#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string frontend(const std::string& rel) { return source("tests/golden/frontend/" + rel); }

// The 16-bit samples of a mono WAV file (through libsndfile).
std::vector<short> samples_of(const std::string& path, int& rate) {
  SF_INFO info{};
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
  EXPECT_NE(f, nullptr) << path;
  std::vector<short> s(size_t(info.frames) * info.channels);
  sf_read_short(f, s.data(), sf_count_t(s.size()));
  sf_close(f);
  rate = info.samplerate;
  return s;
}

// Writes samples (one channel of `channels`, the others silent) as format.
void write_as(const std::string& path, const std::vector<short>& s, int rate, int format,
              int channels = 1, int channel = 0) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(f, nullptr) << sf_strerror(nullptr);
  // 16-bit containers get the shorts themselves, the others normalised
  // floats x / 32768 (libsndfile scales floats to 16 bits by 32767).
  if ((format & SF_FORMAT_SUBMASK) == SF_FORMAT_PCM_16) {
    std::vector<short> frames(s.size() * channels, 0);
    for (size_t i = 0; i < s.size(); ++i) frames[i * channels + channel] = s[i];
    sf_writef_short(f, frames.data(), sf_count_t(s.size()));
  } else {
    std::vector<float> frames(s.size() * channels, 0.0f);
    for (size_t i = 0; i < s.size(); ++i) frames[i * channels + channel] = s[i] / 32768.0f;
    sf_writef_float(f, frames.data(), sf_count_t(s.size()));
  }
  sf_close(f);
}

struct Case {
  const char* file;
  int format;
  const char* config;  // SOURCEFORMAT and the rest
  int channels = 1, channel = 0;
};

}  // namespace

TEST(WaveBeyondHtk, OtherContainersCodeAsHtkDoesThe16BitWav) {
  int rate = 0;
  const std::vector<short> s = samples_of(frontend("in/speech8k.wav"), rate);
  ASSERT_EQ(rate, 8000);
  const std::string coding = slurp(frontend("cfg/mfcc_0_d_a.cfg"));
  const Case cases[] = {
      {"a.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, "SOURCEFORMAT = FLAC\n"},
      {"a.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_16, "SOURCEFORMAT = AIFF\n"},
      {"a24.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_24, "SOURCEFORMAT = WAV\n"},
      {"a32.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_32, "SOURCEFORMAT = WAV\n"},
      {"af.wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT, "SOURCEFORMAT = WAV\n"},
      {"ax.wav", SF_FORMAT_WAVEX | SF_FORMAT_PCM_16, "SOURCEFORMAT = WAV\n"},
      {"a3.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, "SOURCEFORMAT = WAV\nCHANNEL = 2\n", 3, 1},
      {"a3.sph", SF_FORMAT_NIST | SF_FORMAT_PCM_16, "SOURCEFORMAT = NIST\nCHANNEL = 3\n", 3, 2},
      {"any.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_24, "SOURCEFORMAT = SNDFILE\n"},
  };
  TempDir d;
  for (const Case& c : cases) {
    write_as(d / c.file, s, rate, c.format, c.channels, c.channel);
    spit(d / "c.cfg", coding + c.config);
    const RunResult r = run(tool("HCopy") + " -C c.cfg " + c.file + " out.mfc", d.path());
    ASSERT_EQ(r.status, 0) << c.file << "\n" << r.err;
    EXPECT_TRUE(slurp(d / "out.mfc") == slurp(frontend("out/mfcc_0_d_a_8k.mfc"))) << c.file;
  }
}

TEST(WaveBeyondHtk, LossyOggGivesTheFramesOfTheSignal) {
  int rate = 0;
  const std::vector<short> s = samples_of(frontend("in/speech8k.wav"), rate);
  TempDir d;
  write_as(d / "a.ogg", s, rate, SF_FORMAT_OGG | SF_FORMAT_VORBIS);
  spit(d / "c.cfg", slurp(frontend("cfg/mfcc_0_d_a.cfg")) + "SOURCEFORMAT = OGG\n");
  RunResult r = run(tool("HCopy") + " -C c.cfg a.ogg out.mfc", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  // 2800 samples, 200-sample window every 80: 33 frames of 39 values, CRC.
  EXPECT_EQ(slurp(d / "out.mfc").size(), 12u + 33 * 39 * 4 + 2);
  r = run(tool("HList") + " -h -z -F OGG a.ogg", d.path());
  EXPECT_NE(r.out.find("Num Samples:   2800"), std::string::npos) << r.out;
}

TEST(WaveBeyondHtk, ChannelChoiceErrorsAndUnreadableFiles) {
  int rate = 0;
  const std::vector<short> s = samples_of(frontend("in/speech8k.wav"), rate);
  TempDir d;
  write_as(d / "a3.wav", s, rate, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 3, 0);
  spit(d / "c.cfg", slurp(frontend("cfg/mfcc_0_d_a.cfg")) + "CHANNEL = 4\n");
  RunResult r = run(tool("HCopy") + " -C c.cfg a3.wav out.mfc", d.path());
  EXPECT_EQ(r.status, 26) << r.err;
  EXPECT_NE(r.err.find("CHANNEL = 4 but a3.wav has 3 channels"), std::string::npos) << r.err;
  spit(d / "junk.flac", "not a flac file at all");
  r = run(tool("HList") + " -F FLAC junk.flac", d.path());
  EXPECT_EQ(r.status, 89) << r.err;
  EXPECT_NE(r.err.find("cannot read junk.flac as FLAC"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(d / "out.mfc").good());
}
