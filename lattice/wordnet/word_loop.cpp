#include "lattice/wordnet/word_loop.h"

#include <cmath>

#include "htkio/base/error.h"

namespace ghtk {

Lattice build_word_loop(const Dictionary& dict,
                        const std::optional<std::pair<std::string, std::string>>& bracket) {
  std::vector<std::string> words;
  for (const auto& w : dict.words())
    if (w != "!NULL") words.push_back(w);
  if (words.empty()) raise(3013, "HBuild: word list is empty");
  const int nw = static_cast<int>(words.size());
  const int nn = nw + 4;
  Lattice lat;
  lat.nodes.resize(nn);
  for (int i = 0; i < nw; ++i) lat.nodes[2 + i].word = words[i];
  auto link = [&](int s, int e, double lm) {
    SlfLink l;
    l.start = s;
    l.end = e;
    l.lm = lm;
    lat.links.push_back(l);
  };
  link(0, 1, 0.0);
  link(nn - 2, nn - 1, 0.0);
  link(nn - 2, 1, 0.0);
  const double p = std::log(1.0 / static_cast<float>(nw));
  for (int i = 0; i < nw; ++i) link(1, 2 + i, p);
  for (int i = 0; i < nw; ++i) link(2 + i, nn - 2, 0.0);
  if (bracket) {
    lat.nodes[0].word = bracket->first;
    lat.nodes[nn - 1].word = bracket->second;
  }
  lat.has_lm = true;
  return lat;
}

}  // namespace ghtk
