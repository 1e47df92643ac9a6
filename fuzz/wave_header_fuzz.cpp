// libFuzzer target: the waveform header parsers (and the sample decoding
// behind them) on arbitrary bytes, as every SOURCEFORMAT reads them. The
// first byte picks the format and the configuration (byte order, channel,
// header size); a malformed file must end in an HtkError, never in a
// crash, a hang or undefined behaviour.
//
//   build-fuzz/fuzz/wave_header_fuzz -max_total_time=300 fuzz/corpus
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "htkio/base/error.h"
#include "htkio/wave/waveform.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kFormats[] = {"WAV", "NIST", "TIMIT", "NOHEAD", "ALIEN"};
  const uint8_t pick = data[0];
  ghtk::WaveReadOptions opt;
  if (pick & 0x08) opt.little_endian = (pick & 0x10) != 0;
  if (pick & 0x20) opt.channel = (pick & 0x40) ? ghtk::ChannelChoice::Right : ghtk::ChannelChoice::Left;
  if (pick & 0x80) {
    opt.channel = ghtk::ChannelChoice::Number;
    opt.channel_number = (pick >> 5) & 3;
  }
  opt.header_size = pick & 0x07;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    ghtk::decode_waveform(bytes, kFormats[pick % 5], opt, "fuzz.wav");
  } catch (const ghtk::HtkError&) {
  }
  return 0;
}
