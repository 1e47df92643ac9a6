// SOURCEFORMAT dispatch: HTK's own formats by our readers (they give HTK's
// exact samples), libsndfile for the formats and encodings HTK refuses.
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/wave/wave_formats.h"
#include "htkio/wave/waveform.h"

namespace ghtk {
namespace {

bool is_sndfile_format(const std::string& f) {
  return f == "FLAC" || f == "AIFF" || f == "OGG" || f == "SNDFILE";
}

Waveform sndfile_or_refuse(std::string_view bytes, const WaveReadOptions& opt,
                           const std::string& name, const WaveRefusal& refusal) {
  std::string why;
  if (auto w = decode_with_sndfile(bytes, opt, name, why)) return *std::move(w);
  raise(refusal.code, refusal.message);
}

Waveform decode_header_and_data(std::string_view bytes, const std::string& f,
                                const WaveReadOptions& opt, const std::string& name) {
  WaveRefusal refusal;
  if (f == "WAV" || f == "WAVE") {
    if (auto w = decode_riff_wav(bytes, opt, name, refusal)) return *std::move(w);
    return sndfile_or_refuse(bytes, opt, name, refusal);
  }
  if (f == "NIST") {
    if (auto w = decode_nist_sphere(bytes, opt, name, refusal)) return *std::move(w);
    return sndfile_or_refuse(bytes, opt, name, refusal);
  }
  if (f == "TIMIT") return decode_timit(bytes, opt, name);
  if (f == "NOHEAD") return decode_headerless(bytes, 0, opt, name);
  if (f == "ALIEN") {
    if (opt.header_size < 0)
      raise(6230, "GetALIENHeaderInfo: HEADERSIZE not set in config (reading " + name + ")");
    return decode_headerless(bytes, opt.header_size, opt, name);
  }
  if (is_sndfile_format(f)) {
    std::string why;
    if (auto w = decode_with_sndfile(bytes, opt, name, why)) return *std::move(w);
    raise(6251, "ReadSndFile: cannot read " + name + " as " + f + ": " + why);
  }
  raise(6270, "OpenWaveInput: Unknown format " + f + " (reading " + name + ")");
}

}  // namespace

bool is_waveform_format(const std::string& f) {
  return f == "WAV" || f == "WAVE" || f == "NIST" || f == "TIMIT" || f == "NOHEAD" ||
         f == "ALIEN" || is_sndfile_format(f);
}

WaveReadOptions WaveReadOptions::from_config(const Config& cfg) {
  WaveReadOptions o;
  if (auto b = cfg.get_string("HWAVE", "BYTEORDER")) o.little_endian = *b == "VAX";
  if (auto h = cfg.get_int("HWAVE", "HEADERSIZE")) o.header_size = *h;
  if (auto m = cfg.get_string("HWAVE", "STEREOMODE")) {
    const std::string& mode = *m;
    if (mode == "LEFT") o.channel = ChannelChoice::Left;
    else if (mode == "RIGHT") o.channel = ChannelChoice::Right;
  }
  if (auto c = cfg.get_int("HWAVE", "CHANNEL")) {
    o.channel = ChannelChoice::Number;
    o.channel_number = static_cast<int>(*c);
  }
  return o;
}

Waveform decode_waveform(std::string_view bytes, const std::string& format,
                         const WaveReadOptions& opt, const std::string& name) {
  try {
    return decode_header_and_data(bytes, format, opt, name);
  } catch (HtkError& e) {
    if (e.code() == 6253) throw e.wrap(6213, "OpenWaveInput: LoadData failed");
    if (e.code() == 6270) throw;  // already HWave's own frame
    throw e.wrap(6213, "OpenWaveInput: Get[format]HeaderInfo failed");
  }
}

}  // namespace ghtk
