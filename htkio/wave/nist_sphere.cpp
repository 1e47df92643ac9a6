// NIST SPHERE files as HWave reads them: a text header ("NIST_1A", its
// size, "name -type value" lines up to "end_head"), then the samples: 16-bit
// PCM in the sample_byte_format order ("01" little, "10" big-endian),
// MIT shortpack-v0, or interleaved two-channel mu-law. HTK refuses the rest
// (mono mu-law, multi-channel PCM, ...) and Shorten compression.
#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "htkio/wave/byte_reader.h"
#include "htkio/wave/g711.h"
#include "htkio/wave/pcm.h"
#include "htkio/wave/wave_channels.h"
#include "htkio/wave/wave_formats.h"

namespace ghtk {
namespace {

constexpr const char* kFn = "GetNISTHeaderInfo";

// HWave's header tokenizer: white-space separated words, lines ended by LF.
class NistHeader {
 public:
  NistHeader(std::string_view bytes, const std::string& name) : r_(bytes, name, kFn), name_(name) {}

  std::string token() {
    while (!r_.at_end() && std::isspace(peek())) r_.skip(1);
    std::string t;
    do t += char(*r_.take(1));
    while (!r_.at_end() && !std::isspace(peek()) && t.size() < 99);
    return t;
  }
  void skip_line() {
    while (*r_.take(1) != '\n') {
    }
  }
  long int_value() {
    if (token() != "-i") fail("NIST type indicator -i expected");
    return std::atol(token().c_str());
  }
  std::string string_value() {
    const std::string type = token();
    if (type.size() < 2 || type[0] != '-' || type[1] != 's') fail("NIST type indicator -s expected");
    std::string s = token();
    if (std::atol(type.c_str() + 2) != long(s.size())) fail("bad string length");
    return s;
  }
  size_t pos() const { return r_.pos(); }
  [[noreturn]] void fail(const std::string& why) const {
    raise(6251, strf("%s: %s in NIST header of %s", kFn, why.c_str(), name_.c_str()));
  }

 private:
  int peek() const { return r_.peek(); }
  ByteReader r_;
  const std::string& name_;
};

// MIT shortpack-v0 blocks: a sample count byte, a bit count byte (magnitude
// bits, at most 15), then per sample a sign bit and the magnitude, most
// significant bit first, the block padded to an even number of bytes. A
// negative zero is -32768.
std::vector<int16_t> unpack_shortpack(std::string_view data, size_t n_samples,
                                      const std::string& name) {
  ByteReader r(data, name, "DecompressShortPack");
  std::vector<int16_t> out;
  out.reserve(std::min(n_samples, data.size() * 8));  // a sample takes a bit at least
  while (out.size() < n_samples) {
    const int count = *r.take(1), bits = *r.take(1);
    if (bits > 15)
      raise(6254, strf("GetShortPackBlock: %d bits/sample in %s", bits, name.c_str()));
    const size_t n_bytes = (size_t(count) * (bits + 1) + 7) / 8;
    const unsigned char* p = r.take(n_bytes);
    if (n_bytes % 2) r.skip(1);
    size_t bit = 0;
    auto next_bit = [&] {
      const int b = (p[bit / 8] >> (7 - bit % 8)) & 1;
      ++bit;
      return b;
    };
    for (int i = 0; i < count; ++i) {
      const bool negative = next_bit();
      int v = 0;
      for (int k = 0; k < bits; ++k) v = (v << 1) | next_bit();
      out.push_back(static_cast<int16_t>(negative ? (v == 0 ? -32768 : -v) : v));
    }
  }
  if (out.size() != n_samples)
    raise(6254, strf("DecompressShortPack: %zu samples decompressed, %zu expected in %s",
                     out.size(), n_samples, name.c_str()));
  return out;
}

}  // namespace

std::optional<Waveform> decode_nist_sphere(std::string_view bytes, const WaveReadOptions& opt,
                                           const std::string& name, WaveRefusal& refusal) {
  NistHeader h(bytes, name);
  if (h.token().substr(0, 4) != "NIST") h.fail("NIST header label missing");
  h.skip_line();
  const long header_size = std::atol(h.token().c_str());
  h.skip_line();
  long count = -1, rate = -1, n_bytes = -1;
  std::string byte_format, coding, refused;
  bool interleaved = false;
  for (std::string t = h.token(); t != "end_head"; t = h.token()) {
    if (t == "sample_count") count = h.int_value();
    else if (t == "sample_rate") rate = h.int_value();
    else if (t == "sample_n_bytes") n_bytes = h.int_value();
    else if (t == "sample_byte_format") byte_format = h.string_value();
    else if (t == "sample_coding") coding = h.string_value();
    else if (t == "channels_interleaved") interleaved = h.string_value() == "TRUE" || interleaved;
    else if (t == "channel_count") {
      const long channels = h.int_value();
      if (channels == 2) interleaved = true;
      else if (channels != 1) refused = strf("channel count = %ld", channels);
    }
    h.skip_line();
  }
  if (!refused.empty()) {
    refusal = {6251, strf("%s: %s in NIST header of %s", kFn, refused.c_str(), name.c_str())};
    return std::nullopt;
  }
  if (n_bytes < 1 || n_bytes > 2) h.fail(strf("sample size = %ld", n_bytes));
  if (count < 0)
    raise(6252, strf("%s: Num samples undefined in NIST header of %s", kFn, name.c_str()));
  if (rate <= 0)
    raise(6252, strf("%s: Sample Rate undefined in NIST header of %s", kFn, name.c_str()));
  if (coding == "ulaw") coding = "mu-law";
  if (interleaved) coding += "-interleaved";
  if (byte_format == "shortpack-v0") coding = byte_format;
  if (header_size < 0 || size_t(header_size) < h.pos()) h.fail("header runs past its size");

  Waveform w;
  w.sample_period = 1.0e7 / double(float(rate));
  const size_t start = size_t(header_size), n = size_t(count);
  std::vector<int16_t> raw;
  int channels = 1;
  if (coding.empty() || coding == "pcm") {
    // HWave reads 16-bit words whatever sample_n_bytes says; a byte format
    // other than 01/10 is read in the machine's (little-endian) order.
    const bool little = byte_format == "01"   ? opt.little_endian.value_or(true)
                        : byte_format == "10" ? opt.little_endian.value_or(false)
                                              : true;
    raw = load_pcm16(bytes, start, n, little, name);
  } else if (coding.find("shortpack") != std::string::npos) {
    raw = unpack_shortpack(load_bytes(bytes, start, bytes.size() - std::min(start, bytes.size()), name),
                           n, name);
  } else if (coding.find("embedded-shorten") != std::string::npos) {
    HtkError e(6201, "ConvertNISTData: NIST Shorten Compression not implemented (" + name + ")");
    throw e.wrap(6270, "OpenWaveInput: No Convertor for format NIST");
  } else if (coding.find("mu-law-interleaved") != std::string::npos) {
    const std::string_view d = load_bytes(bytes, start, 2 * n, name);
    raw.resize(2 * n);
    for (size_t i = 0; i < 2 * n; ++i) raw[i] = mulaw_to_linear(static_cast<uint8_t>(d[i]));
    channels = 2;
  } else {
    refusal = {6251, strf("%s: unknown byte format (sample_coding %s) in NIST header of %s", kFn,
                          coding.c_str(), name.c_str())};
    return std::nullopt;
  }
  w.samples = select_channel(raw, channels, opt, name);
  return w;
}

}  // namespace ghtk
