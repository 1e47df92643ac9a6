#include "htkio/wave/wave_channels.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

// The 0-based channel chosen, or -1 for the mix.
int chosen_channel(int channels, const WaveReadOptions& opt, const std::string& name) {
  switch (opt.channel) {
    case ChannelChoice::Mix: return -1;
    case ChannelChoice::Left: return 0;
    case ChannelChoice::Right: return channels > 1 ? 1 : 0;
    case ChannelChoice::Number:
      if (opt.channel_number < 1 || opt.channel_number > channels)
        raise(6251, strf("SelectChannel: CHANNEL = %d but %s has %d channel%s",
                         opt.channel_number, name.c_str(), channels, channels == 1 ? "" : "s"));
      return opt.channel_number - 1;
  }
  return -1;
}

template <class Sample, class Mix>
std::vector<float> pick(const std::vector<Sample>& in, int channels, const WaveReadOptions& opt,
                        const std::string& name, Mix mix) {
  const size_t frames = in.size() / size_t(channels);
  std::vector<float> out(frames);
  if (channels == 1) {
    for (size_t i = 0; i < frames; ++i) out[i] = float(in[i]);
    return out;
  }
  const int c = chosen_channel(channels, opt, name);
  for (size_t i = 0; i < frames; ++i) {
    const Sample* f = &in[i * channels];
    out[i] = c >= 0 ? float(f[c]) : mix(f, channels);
  }
  return out;
}

}  // namespace

std::vector<float> select_channel(const std::vector<int16_t>& interleaved, int channels,
                                  const WaveReadOptions& opt, const std::string& name) {
  return pick(interleaved, channels, opt, name, [](const int16_t* f, int n) {
    int sum = 0;
    for (int c = 0; c < n; ++c) sum += f[c];
    return float(sum / n);
  });
}

std::vector<float> select_channel(const std::vector<float>& interleaved, int channels,
                                  const WaveReadOptions& opt, const std::string& name) {
  return pick(interleaved, channels, opt, name, [](const float* f, int n) {
    double sum = 0.0;
    for (int c = 0; c < n; ++c) sum += f[c];
    return float(sum / n);
  });
}

}  // namespace ghtk
