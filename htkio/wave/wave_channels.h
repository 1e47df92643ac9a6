// One channel out of interleaved multi-channel samples, as the config
// chooses (STEREOMODE, CHANNEL).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "htkio/wave/waveform.h"

namespace ghtk {

// HTK's integer samples: the mix of two channels is (left + right) / 2 in
// integer arithmetic, as HWave computes it; more channels mix the same way
// (sum / channels).
std::vector<float> select_channel(const std::vector<int16_t>& interleaved, int channels,
                                  const WaveReadOptions& opt, const std::string& name);
// Float samples (libsndfile): the mix is the mean of the channels.
std::vector<float> select_channel(const std::vector<float>& interleaved, int channels,
                                  const WaveReadOptions& opt, const std::string& name);

}  // namespace ghtk
