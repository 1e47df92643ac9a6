// Waveform files as HTK's HWave reads them, decoded from bytes in memory:
// the samples of one channel at 16-bit scale and the sample period the
// header gives. Each format family has its own module (riff_wav, nist_sphere,
// timit, headerless; sndfile_wave for what libsndfile reads beyond HTK);
// decode_waveform picks one by SOURCEFORMAT name.
//
// Errors are HtkErrors with HWave's codes naming the file, under an outer
// frame 6213 "OpenWaveInput: ... failed" as HTK reports them.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "htkio/base/config.h"

namespace ghtk {

struct Waveform {
  std::vector<float> samples;  // one channel, 16-bit scale (HTK's shorts)
  double sample_period = 0.0;  // 100 ns units as the header gives it; 0 = none
};

// Which channel of a multi-channel file is used.
enum class ChannelChoice { Mix, Left, Right, Number };

// The HWAVE configuration that decoding reads.
struct WaveReadOptions {
  // BYTEORDER: set, "VAX" means little-endian data and any other value
  // big-endian, for every format; unset, each format's own order.
  std::optional<bool> little_endian;
  long header_size = -1;  // HEADERSIZE (ALIEN), -1 = unset
  // STEREOMODE = LEFT | RIGHT (HTK; else the mean of both channels), and
  // our CHANNEL = n (1-based) for any multi-channel file.
  ChannelChoice channel = ChannelChoice::Mix;
  int channel_number = 0;  // with ChannelChoice::Number

  static WaveReadOptions from_config(const Config& cfg);
};

// True for the SOURCEFORMAT names read as waveforms here (WAV, WAVE, NIST,
// TIMIT, NOHEAD, ALIEN, and libsndfile's FLAC, AIFF, OGG, SNDFILE).
bool is_waveform_format(const std::string& format);

// Decodes a whole waveform file held in `bytes` (format as named by
// SOURCEFORMAT, upper case). name is the file shown in messages.
Waveform decode_waveform(std::string_view bytes, const std::string& format,
                         const WaveReadOptions& opt, const std::string& name);

}  // namespace ghtk
