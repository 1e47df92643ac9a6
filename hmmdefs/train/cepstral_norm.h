// Per-speaker cepstral mean and variance normalisation statistics (HCompV
// -c, HTK 3.4.1's CMV mode). The frames of all utterances of a speaker give
// its mean and variance (single-precision sums, per utterance then per
// speaker, as HTK), written as
//   <CEPSNORM> <KIND>  [<NFRAMES> n]  [<MEAN> d ...]  [<VARIANCE> d ...]
// chosen by the -q flags (m, v, mv, nv or nmv).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "htkio/parm/parm.h"

namespace ghtk {

// HTK's banner for the -q flags ("Comptuting side based cepstral mean"...,
// HTK's spelling); nullptr for flags HTK does not know.
const char* cmv_banner(const std::string& flags);

class CmvAccumulator {
 public:
  // Adds one utterance of speaker spk. A speaker whose dimension changes
  // starts again, as in HTK.
  void add(const std::string& spk, const Observations& obs);
  // Speakers in HTK's order: the newest first.
  const std::vector<std::string>& speakers() const { return order_; }
  // The normalisation file of a speaker; kind names the data's kind.
  std::string format(const std::string& spk, const std::string& kind,
                     const std::string& flags) const;

 private:
  struct Sums {
    std::vector<float> sum, sq;
    int frames = 0;
  };
  std::map<std::string, Sums> sums_;
  std::vector<std::string> order_;
};

}  // namespace ghtk
