#include "hmmdefs/train/cepstral_norm.h"

#include "htkio/base/strings.h"

namespace ghtk {

const char* cmv_banner(const std::string& flags) {
  if (flags == "m") return "Comptuting side based cepstral mean";
  if (flags == "v") return "Computing side based cepstral variance normaliser";
  if (flags == "mv") return "Comptuting side based cepstral mean & variance normaliser";
  if (flags == "nv") return "Comptuting side based frame number & variance normaliser";
  if (flags == "nmv")
    return "Comptuting side based frame number & cepstral mean & variance normaliser";
  return nullptr;
}

void CmvAccumulator::add(const std::string& spk, const Observations& obs) {
  const int dim = obs.dim();
  // One utterance's sums first, then added to its speaker's, as HTK.
  std::vector<float> sum(dim, 0.0f), sq(dim, 0.0f);
  for (int t = 0; t < obs.frames(); ++t)
    for (int i = 0; i < dim; ++i) {
      const float x = obs.data(t, i);
      sum[i] += x;
      sq[i] += x * x;
    }
  auto it = sums_.find(spk);
  if (it == sums_.end() || int(it->second.sum.size()) != dim) {
    if (it == sums_.end()) order_.insert(order_.begin(), spk);
    Sums& a = sums_[spk];
    a.sum = sum;
    a.sq = sq;
    a.frames = obs.frames();
    return;
  }
  Sums& a = it->second;
  for (int i = 0; i < dim; ++i) {
    a.sum[i] += sum[i];
    a.sq[i] += sq[i];
  }
  a.frames += obs.frames();
}

std::string CmvAccumulator::format(const std::string& spk, const std::string& kind,
                                   const std::string& flags) const {
  const Sums& a = sums_.at(spk);
  std::string out = "<CEPSNORM> <" + kind + ">";
  if (flags.find('n') != std::string::npos) out += strf("\n<NFRAMES> %d", a.frames);
  const int d = int(a.sum.size());
  const float n = float(a.frames);
  std::vector<float> mean(d), var(d);
  for (int i = 0; i < d; ++i) mean[i] = a.sum[i] / n;
  for (int i = 0; i < d; ++i) var[i] = a.sq[i] / n - mean[i] * mean[i];
  if (flags.find('m') != std::string::npos) {
    out += strf("\n<MEAN> %d\n", d);
    for (float m : mean) out += strf(" %e", double(m));
  }
  if (flags.find('v') != std::string::npos) {
    out += strf("\n<VARIANCE> %d\n", d);
    for (float v : var) out += strf(" %e", double(v));
  }
  return out + "\n";
}

}  // namespace ghtk
