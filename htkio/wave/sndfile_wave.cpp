// Files HTK cannot read, through libsndfile reading from memory: FLAC,
// AIFF, OGG/Vorbis, 24/32-bit and float WAV, WAVE_FORMAT_EXTENSIBLE, any
// channel count. Samples come as libsndfile's normalised floats scaled to
// HTK's 16-bit range (16-bit data thus keeps its exact integer values).
#include <sndfile.h>

#include <cstring>

#include "htkio/base/strings.h"
#include "htkio/wave/wave_channels.h"
#include "htkio/wave/wave_formats.h"

namespace ghtk {
namespace {

struct MemoryFile {
  std::string_view bytes;
  sf_count_t pos = 0;
};

sf_count_t mem_length(void* u) { return sf_count_t(static_cast<MemoryFile*>(u)->bytes.size()); }

sf_count_t mem_seek(sf_count_t offset, int whence, void* u) {
  auto* m = static_cast<MemoryFile*>(u);
  const sf_count_t size = sf_count_t(m->bytes.size());
  sf_count_t p = whence == SEEK_SET ? offset : whence == SEEK_CUR ? m->pos + offset : size + offset;
  if (p < 0 || p > size) return -1;
  m->pos = p;
  return p;
}

sf_count_t mem_read(void* out, sf_count_t n, void* u) {
  auto* m = static_cast<MemoryFile*>(u);
  const sf_count_t size = sf_count_t(m->bytes.size());
  if (n > size - m->pos) n = size - m->pos;
  if (n <= 0) return 0;
  std::memcpy(out, m->bytes.data() + m->pos, size_t(n));
  m->pos += n;
  return n;
}

sf_count_t mem_write(const void*, sf_count_t, void*) { return 0; }
sf_count_t mem_tell(void* u) { return static_cast<MemoryFile*>(u)->pos; }

}  // namespace

std::optional<Waveform> decode_with_sndfile(std::string_view bytes, const WaveReadOptions& opt,
                                            const std::string& name, std::string& error) {
  SF_VIRTUAL_IO io{mem_length, mem_seek, mem_read, mem_write, mem_tell};
  MemoryFile file{bytes, 0};
  SF_INFO info{};
  SNDFILE* sf = sf_open_virtual(&io, SFM_READ, &info, &file);
  if (!sf) {
    error = sf_strerror(nullptr);
    return std::nullopt;
  }
  if (info.channels < 1 || info.samplerate <= 0 || info.frames < 0) {
    sf_close(sf);
    error = "no channels or no sample rate";
    return std::nullopt;
  }
  sf_command(sf, SFC_SET_NORM_FLOAT, nullptr, SF_TRUE);
  // Read in blocks, so that memory follows the data rather than a header's
  // frame count.
  std::vector<float> interleaved;
  const sf_count_t block = 16384;
  sf_count_t got = 0;
  for (;;) {
    interleaved.resize(size_t(got + block) * size_t(info.channels));
    const sf_count_t n = sf_readf_float(sf, interleaved.data() + size_t(got) * info.channels, block);
    if (n <= 0) break;
    got += n;
  }
  interleaved.resize(size_t(got) * size_t(info.channels));
  sf_close(sf);
  if (got != info.frames) {
    error = strf("%lld of %lld frames readable", static_cast<long long>(got),
                 static_cast<long long>(info.frames));
    return std::nullopt;
  }
  for (float& x : interleaved) x *= 32768.0f;
  Waveform w;
  w.sample_period = 1.0e7 / double(float(info.samplerate));
  w.samples = select_channel(interleaved, info.channels, opt, name);
  return w;
}

}  // namespace ghtk
