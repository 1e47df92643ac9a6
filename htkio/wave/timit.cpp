// TIMIT files: a 12-byte header (header size, version, channel count and a
// rate code as 16-bit words, the sample count as a 32-bit word, VAX order
// unless BYTEORDER) and 16-bit samples. The sample period is 2.5 x the code.
#include "htkio/wave/byte_reader.h"
#include "htkio/wave/pcm.h"
#include "htkio/wave/wave_formats.h"

namespace ghtk {

Waveform decode_timit(std::string_view bytes, const WaveReadOptions& opt, const std::string& name) {
  constexpr const char* kFn = "GetTIMITHeaderInfo";
  const bool little = opt.little_endian.value_or(true);
  if (bytes.size() < 12)
    raise(6250, strf("%s: Cannot read TIMIT format header of %s", kFn, name.c_str()));
  ByteReader r(bytes, name, kFn);
  r.skip(4);  // header size, version
  const auto channels = static_cast<int16_t>(r.u16(!little));
  const auto rate_code = static_cast<int16_t>(r.u16(!little));
  const auto count = static_cast<int32_t>(r.u32(!little));
  if (count < 0 || rate_code < 0 || channels < 0 || channels > 8)
    raise(6251, strf("%s: Bad Numbers in TIMIT format header of %s (%d samples, rate code %d, "
                     "%d channels)",
                     kFn, name.c_str(), count, rate_code, channels));
  Waveform w;
  w.sample_period = rate_code * 2.5;
  const std::vector<int16_t> raw = load_pcm16(bytes, 12, size_t(count), little, name);
  w.samples.assign(raw.begin(), raw.end());
  return w;
}

}  // namespace ghtk
