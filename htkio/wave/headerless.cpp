// NOHEAD and ALIEN files: 16-bit samples after a header of known size (0, or
// HEADERSIZE) that is skipped; the count comes from the file size and the
// sample period from SOURCERATE. Machine byte order unless BYTEORDER.
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/wave/pcm.h"
#include "htkio/wave/wave_formats.h"

namespace ghtk {

Waveform decode_headerless(std::string_view bytes, long header_size, const WaveReadOptions& opt,
                           const std::string& name) {
  if (header_size < 0 || size_t(header_size) > bytes.size())
    raise(6250, strf("ConsumeHeader: header size %ld is beyond the %zu bytes of %s", header_size,
                     bytes.size(), name.c_str()));
  const size_t n = (bytes.size() - size_t(header_size)) / 2;
  const std::vector<int16_t> raw =
      load_pcm16(bytes, size_t(header_size), n, opt.little_endian.value_or(true), name);
  Waveform w;
  w.samples.assign(raw.begin(), raw.end());
  return w;
}

}  // namespace ghtk
