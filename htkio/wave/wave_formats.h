// The format readers behind decode_waveform (one module each). A reader
// that meets an encoding HTK refuses returns nullopt and says why in
// `refusal`, so that libsndfile can be tried before the error is raised.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "htkio/wave/waveform.h"

namespace ghtk {

struct WaveRefusal {
  int code = 0;
  std::string message;
};

// riff_wav.cpp: Microsoft RIFF WAVE, PCM 8/16 bit, mu-law, A-law, 1-2 channels.
std::optional<Waveform> decode_riff_wav(std::string_view bytes, const WaveReadOptions& opt,
                                        const std::string& name, WaveRefusal& refusal);
// nist_sphere.cpp: NIST SPHERE headers: 16-bit PCM, shortpack, interleaved mu-law.
std::optional<Waveform> decode_nist_sphere(std::string_view bytes, const WaveReadOptions& opt,
                                           const std::string& name, WaveRefusal& refusal);
// timit.cpp: the 12-byte TIMIT header.
Waveform decode_timit(std::string_view bytes, const WaveReadOptions& opt, const std::string& name);
// headerless.cpp: NOHEAD (header_size 0) and ALIEN (HEADERSIZE) raw 16-bit samples.
Waveform decode_headerless(std::string_view bytes, long header_size, const WaveReadOptions& opt,
                           const std::string& name);
// sndfile_wave.cpp: anything libsndfile reads (FLAC, AIFF, OGG, 24-bit and
// float WAV, ...). nullopt with `error` set when libsndfile cannot read it.
std::optional<Waveform> decode_with_sndfile(std::string_view bytes, const WaveReadOptions& opt,
                                            const std::string& name, std::string& error);

}  // namespace ghtk
