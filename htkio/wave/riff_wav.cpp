// Microsoft RIFF WAVE files as HWave reads them: chunks up to "data", whose
// length gives the sample count; PCM 8 bit (unsigned, x*256-32768), 16 bit
// (little-endian unless BYTEORDER), mu-law and A-law; mono or stereo.
#include <cstring>

#include "htkio/wave/byte_reader.h"
#include "htkio/wave/g711.h"
#include "htkio/wave/pcm.h"
#include "htkio/wave/wave_channels.h"
#include "htkio/wave/wave_formats.h"

namespace ghtk {
namespace {

constexpr int kPcm = 1, kAlaw = 6, kMulaw = 7;
constexpr const char* kFn = "GetWAVHeaderInfo";

struct FmtChunk {
  int type = 0, channels = 0, bits = 0;
  uint32_t rate = 0;
};

// HTK's limits on the fmt chunk; empty when it accepts the encoding.
std::string refusal_of(const FmtChunk& f) {
  if (f.type != kPcm && f.type != kMulaw && f.type != kAlaw)
    return strf("format tag %d: only standard PCM, mu-law & a-law supported", f.type);
  if (f.channels != 1 && f.channels != 2)
    return strf("%d channels: neither mono nor stereo", f.channels);
  if (f.bits != 16 && f.bits != 8) return strf("%d-bit samples: only 8/16 bit audio supported", f.bits);
  if (f.type != kPcm && f.bits != 8) return "only 8-bit mu-law/a-law supported";
  return "";
}

}  // namespace

std::optional<Waveform> decode_riff_wav(std::string_view bytes, const WaveReadOptions& opt,
                                        const std::string& name, WaveRefusal& refusal) {
  ByteReader r(bytes, name, kFn);
  const bool big = !opt.little_endian.value_or(true);
  if (r.left() < 12 || r.text(4) != "RIFF")
    raise(6251, strf("%s: Input file %s is not in RIFF format", kFn, name.c_str()));
  r.skip(4);
  if (r.text(4) != "WAVE")
    raise(6251, strf("%s: Input file %s is not in WAVE format", kFn, name.c_str()));
  FmtChunk fmt;
  bool have_fmt = false;
  uint32_t data_len = 0;
  for (;;) {
    if (r.left() < 8) raise(6251, strf("%s: No data portion in WAVE file %s", kFn, name.c_str()));
    const std::string_view id = r.text(4);
    const uint32_t len = r.u32(big);
    if (id == "data") {
      data_len = len;
      break;
    }
    const size_t chunk_end = r.pos() + len;
    if (id == "fmt ") {
      if (len < 16)
        raise(6251, strf("%s: fmt chunk of %u bytes in %s", kFn, len, name.c_str()));
      fmt.type = r.u16(big);
      fmt.channels = r.u16(big);
      fmt.rate = r.u32(big);
      r.skip(6);  // average bytes per second, block align
      fmt.bits = r.u16(big);
      have_fmt = true;
      const std::string why = refusal_of(fmt);
      if (!why.empty()) {
        refusal = {6251, strf("%s: %s in %s", kFn, why.c_str(), name.c_str())};
        return std::nullopt;
      }
      if (fmt.rate == 0) raise(6251, strf("%s: sample rate 0 in %s", kFn, name.c_str()));
    }
    // Chunks are word aligned: an odd length is followed by a pad byte.
    r.seek(std::min(chunk_end + (len & 1), r.size()));
  }
  if (!have_fmt)
    raise(6251, strf("%s: no fmt chunk before the data of %s", kFn, name.c_str()));

  Waveform w;
  w.sample_period = 1.0e7 / double(float(fmt.rate));
  std::vector<int16_t> raw;
  if (fmt.bits == 16) {
    raw = load_pcm16(bytes, r.pos(), data_len / 2, !big, name);
  } else {
    const std::string_view d = load_bytes(bytes, r.pos(), data_len, name);
    raw.resize(d.size());
    for (size_t i = 0; i < d.size(); ++i) {
      const auto c = static_cast<uint8_t>(d[i]);
      raw[i] = fmt.type == kMulaw  ? mulaw_to_linear(c)
               : fmt.type == kAlaw ? alaw_to_linear(c)
                                   : static_cast<int16_t>(c * 256 - 32768);
    }
  }
  w.samples = select_channel(raw, fmt.channels, opt, name);
  return w;
}

}  // namespace ghtk
