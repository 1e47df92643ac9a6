// The waveform readers on bytes built here: each format's layout, HTK's
// channel and byte-order rules, and every error path (code and file name).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "htkio/wave/g711.h"
#include "htkio/wave/waveform.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

std::string le16(int v) { return {char(v & 0xff), char((v >> 8) & 0xff)}; }
std::string be16(int v) { return {char((v >> 8) & 0xff), char(v & 0xff)}; }
std::string le32(uint32_t v) { return le16(v & 0xffff) + le16(v >> 16); }

// A RIFF WAVE file: fmt (tag, channels, rate, bits), extra chunks before
// it, then data (its length as given, or the bytes' own).
std::string riff(int tag, int channels, uint32_t rate, int bits, const std::string& data,
                 const std::string& before = "", long data_len = -1) {
  std::string fmt = le16(tag) + le16(channels) + le32(rate) + le32(rate * channels * bits / 8) +
                    le16(channels * bits / 8) + le16(bits);
  std::string body = "WAVE" + before + "fmt " + le32(fmt.size()) + fmt + "data" +
                     le32(data_len < 0 ? data.size() : uint32_t(data_len)) + data;
  return "RIFF" + le32(body.size()) + body;
}

std::string pcm16(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += le16(x);
  return s;
}

Waveform decode(const std::string& bytes, const std::string& fmt, const std::string& cfg = "") {
  Config c;
  c.load_text(cfg, "cfg");
  return decode_waveform(bytes, fmt, WaveReadOptions::from_config(c), "x.wav");
}

std::vector<float> floats(const std::vector<int>& v) { return {v.begin(), v.end()}; }

// The error decode() throws: its innermost code, its outer HWave frame and
// the file named.
void expect_error(const std::string& bytes, const std::string& fmt, int code,
                  const std::string& text, const std::string& cfg = "") {
  const HtkError e = expect_htk_error([&] { decode(bytes, fmt, cfg); });
  ASSERT_FALSE(e.frames().empty());
  EXPECT_EQ(e.frames().front().code, code) << e.what();
  EXPECT_NE(e.frames().front().text.find(text), std::string::npos) << e.frames().front().text;
  EXPECT_NE(std::string(e.frames().front().text).find("x.wav"), std::string::npos)
      << e.frames().front().text;
}

std::string nist(const std::string& fields, const std::string& data) {
  std::string h = "NIST_1A\n   1024\n" + fields + "end_head\n";
  h.resize(1024, ' ');
  return h + data;
}

}  // namespace

TEST(Wav, Pcm16MonoAndItsSamplePeriod) {
  const Waveform w = decode(riff(1, 1, 16000, 16, pcm16({1, -2, 32767, -32768})), "WAV");
  EXPECT_EQ(w.samples, floats({1, -2, 32767, -32768}));
  EXPECT_EQ(w.sample_period, 625.0);
  // 22.05 kHz: HTK's 1e7 / (float)rate, not an integer.
  EXPECT_DOUBLE_EQ(decode(riff(1, 1, 22050, 16, ""), "WAVE").sample_period, 1.0e7 / 22050.0);
}

TEST(Wav, EightBitMuLawALawAndOtherChunks) {
  EXPECT_EQ(decode(riff(1, 1, 8000, 8, std::string("\x00\x80\xff", 3)), "WAV").samples,
            floats({-32768, 0, 32512}));
  EXPECT_EQ(decode(riff(7, 1, 8000, 8, std::string("\x00\x7f\x80", 3)), "WAV").samples,
            floats({-32124, 0, 32124}));
  EXPECT_EQ(decode(riff(6, 1, 8000, 8, std::string("\x00\xd5", 2)), "WAV").samples,
            floats({-5504, 8}));
  // A LIST chunk of odd length (padded) before fmt.
  const std::string list = "LIST" + le32(3) + "abc" + std::string(1, '\0');
  EXPECT_EQ(decode(riff(1, 1, 8000, 16, pcm16({7}), list), "WAV").samples, floats({7}));
}

TEST(Wav, StereoAsHtkMixesOrPicksAChannel) {
  const std::string st = riff(1, 2, 8000, 16, pcm16({-3, 0, 10, 20, 5, 6}));
  // (l + r) / 2 in integers, truncated towards zero as HWave.
  EXPECT_EQ(decode(st, "WAV").samples, floats({-1, 15, 5}));
  EXPECT_EQ(decode(st, "WAV", "STEREOMODE = LEFT\n").samples, floats({-3, 10, 5}));
  EXPECT_EQ(decode(st, "WAV", "STEREOMODE = RIGHT\n").samples, floats({0, 20, 6}));
  EXPECT_EQ(decode(st, "WAV", "CHANNEL = 2\n").samples, floats({0, 20, 6}));
  expect_error(st, "WAV", 6251, "CHANNEL = 3 but x.wav has 2 channels", "CHANNEL = 3\n");
}

TEST(Wav, ByteOrderAsBYTEORDERSays) {
  std::string be = "RIFF" + le32(0) + "WAVE";
  auto be32 = [](uint32_t v) { return be16(v >> 16) + be16(v & 0xffff); };
  be += "fmt " + be32(16) + be16(1) + be16(1) + be32(8000) + be32(16000) + be16(2) + be16(16);
  be += "data" + be32(4) + be16(300) + be16(-2);
  EXPECT_EQ(decode(be, "WAV", "BYTEORDER = SUN\n").samples, floats({300, -2}));
}

TEST(Wav, WhatHtkRefusesAndBrokenFiles) {
  expect_error("RIFX" + std::string(40, '\0'), "WAV", 6251, "not in RIFF format");
  expect_error("RIFF" + le32(4) + "AVI ", "WAV", 6251, "not in WAVE format");
  expect_error("RIFF" + le32(4) + "WAVE", "WAV", 6251, "No data portion");
  const std::string no_fmt = "RIFF" + le32(12) + "WAVEdata" + le32(0);
  expect_error(no_fmt, "WAV", 6251, "no fmt chunk");
  expect_error(riff(1, 1, 0, 16, pcm16({1})), "WAV", 6251, "sample rate 0");
  expect_error(riff(1, 1, 8000, 16, pcm16({1, 2}), "", 100), "WAV", 6253, "holds 4 data bytes");
  std::string short_fmt = "RIFF" + le32(20) + "WAVEfmt " + le32(4) + le32(0);
  expect_error(short_fmt, "WAV", 6251, "fmt chunk of 4 bytes");
  // An encoding neither HTK nor libsndfile reads (IEEE float without its
  // data is still refused with HTK's message).
  expect_error(riff(2, 1, 8000, 4, "xx"), "WAV", 6251, "only standard PCM");
  const HtkError e = expect_htk_error([&] { decode("RIFX", "WAV"); });
  EXPECT_EQ(e.code(), 6213);
  EXPECT_EQ(e.frames().back().text, "OpenWaveInput: Get[format]HeaderInfo failed");
}

TEST(Nist, PcmInEitherByteOrderAndInterleavedMuLaw) {
  const std::string f = "sample_count -i 2\nsample_n_bytes -i 2\nsample_rate -i 16000\n";
  Waveform w = decode(nist(f + "sample_byte_format -s2 10\n", be16(513) + be16(-1)), "NIST");
  EXPECT_EQ(w.samples, floats({513, -1}));
  EXPECT_EQ(w.sample_period, 625.0);
  w = decode(nist(f + "sample_byte_format -s2 01\nsample_coding -s3 pcm\n", pcm16({9, -9})), "NIST");
  EXPECT_EQ(w.samples, floats({9, -9}));
  const std::string mu = "sample_count -i 2\nsample_n_bytes -i 1\nsample_rate -i 8000\n"
                         "channel_count -i 2\nsample_coding -s4 ulaw\n";
  EXPECT_EQ(decode(nist(mu, std::string("\x00\x80\x7f\x7f", 4)), "NIST").samples,
            floats({0, 0}));
  EXPECT_EQ(decode(nist(mu, std::string("\x00\x80\x7f\x7f", 4)), "NIST", "STEREOMODE = LEFT\n")
                .samples,
            floats({-32124, 0}));
}

TEST(Nist, ShortpackBlocks) {
  // One block of 3 samples, 3 magnitude bits each: +5, -3, -0 (= -32768):
  // bits 0101 1011 1000 -> 0x5b 0x80, then a pad byte to an even length.
  const std::string data = std::string("\x03\x03\x5b\x80", 4);
  const std::string f = "sample_count -i 3\nsample_n_bytes -i 2\nsample_rate -i 8000\n"
                        "sample_byte_format -s12 shortpack-v0\n";
  EXPECT_EQ(decode(nist(f, data), "NIST").samples, floats({5, -3, -32768}));
  expect_error(nist(f, std::string("\x03\x10", 2)), "NIST", 6254, "16 bits/sample");
}

TEST(Nist, HeaderErrors) {
  const std::string rate = "sample_rate -i 8000\n", bytes2 = "sample_n_bytes -i 2\n";
  expect_error("SPHERE\n", "NIST", 6251, "NIST header label missing");
  expect_error(nist(rate + "sample_count -i 2\n", ""), "NIST", 6251, "sample size = -1");
  expect_error(nist(rate + bytes2, ""), "NIST", 6252, "Num samples undefined");
  expect_error(nist(bytes2 + "sample_count -i 2\n", ""), "NIST", 6252, "Sample Rate undefined");
  expect_error(nist(rate + bytes2 + "sample_count -r 2\n", ""), "NIST", 6251, "-i expected");
  expect_error(nist(rate + bytes2 + "sample_coding -s9 pcm\n", ""), "NIST", 6251,
               "bad string length");
  expect_error(nist(rate + bytes2 + "sample_count -i 4\n", pcm16({1})), "NIST", 6253, "LoadData");
  expect_error("NIST_1A\n   20\n" + rate + bytes2 + "sample_count -i 4\nend_head\n", "NIST", 6251,
               "header runs past its size");
  expect_error("NIST_1A\n   1024\nsample_count -i", "NIST", 6250, "unexpected end of file");
  // Found by the fuzzer: no samples, but a header size beyond the file.
  expect_error("NIST_1A\n   1024\n" + rate + bytes2 + "sample_count -i 0\nend_head\n", "NIST", 6250,
               "header of 1024 bytes");
  // Mono A-law: HTK has no reader for it, nor (from this header) libsndfile.
  expect_error(nist(rate + "sample_n_bytes -i 1\nsample_count -i 1\nsample_coding -s4 alaw\n", "a"),
               "NIST", 6251, "unknown byte format");
  const HtkError e = expect_htk_error([&] {
    decode(nist(rate + bytes2 + "sample_count -i 1\nsample_coding -s8 shorten\n", "ab"), "NIST");
  });
  EXPECT_EQ(e.frames().front().code, 6251);  // "shorten" alone is no known coding
}

TEST(Timit, HeaderAndItsLimits) {
  std::string h = le16(6) + le16(1) + le16(1) + le16(250) + le32(2);
  Waveform w = decode(h + pcm16({100, -100}), "TIMIT");
  EXPECT_EQ(w.samples, floats({100, -100}));
  EXPECT_EQ(w.sample_period, 625.0);
  expect_error(le16(6), "TIMIT", 6250, "Cannot read TIMIT format header");
  expect_error(le16(6) + le16(1) + le16(9) + le16(250) + le32(2), "TIMIT", 6251, "9 channels");
  expect_error(h + pcm16({1}), "TIMIT", 6253, "holds 2 data bytes");
}

TEST(Headerless, NoheadAndAlien) {
  EXPECT_EQ(decode(pcm16({4, 5, 6}) + "x", "NOHEAD").samples, floats({4, 5, 6}));
  EXPECT_EQ(decode(pcm16({4, 5, 6}), "NOHEAD").sample_period, 0.0);
  EXPECT_EQ(decode("HDR" + be16(7), "ALIEN", "HEADERSIZE = 3\nBYTEORDER = SUN\n").samples,
            floats({7}));
  expect_error(pcm16({1}), "ALIEN", 6230, "HEADERSIZE not set");
  expect_error(pcm16({1}), "ALIEN", 6250, "header size 10", "HEADERSIZE = 10\n");
}

TEST(WaveFormats, NamesAndUnknownFormats) {
  for (const char* f : {"WAV", "WAVE", "NIST", "TIMIT", "NOHEAD", "ALIEN", "FLAC", "AIFF", "OGG",
                        "SNDFILE"})
    EXPECT_TRUE(is_waveform_format(f)) << f;
  EXPECT_FALSE(is_waveform_format("HTK"));
  EXPECT_FALSE(is_waveform_format("ESIG"));
  expect_error("", "ESIG", 6270, "Unknown format ESIG");
  expect_error("garbage", "FLAC", 6251, "cannot read x.wav as FLAC");
}

TEST(G711, HtkTables) {
  EXPECT_EQ(mulaw_to_linear(0x00), -32124);
  EXPECT_EQ(mulaw_to_linear(0x7f), 0);
  EXPECT_EQ(mulaw_to_linear(0x80), 32124);
  EXPECT_EQ(mulaw_to_linear(0xff), 0);
  EXPECT_EQ(mulaw_to_linear(0x0f), -16764);
  EXPECT_EQ(alaw_to_linear(0x00), -5504);
  EXPECT_EQ(alaw_to_linear(0x80), 5504);
  EXPECT_EQ(alaw_to_linear(0xd5), 8);
  EXPECT_EQ(alaw_to_linear(0x2a), -32256);
}
