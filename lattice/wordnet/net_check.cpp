#include "lattice/wordnet/net_check.h"

#include <set>

#include "htkio/base/strings.h"
#include "lattice/wordnet/net_queries.h"

namespace ghtk {

NetCheck check_network(const Lattice& lat, const Dictionary* dict,
                       const std::vector<std::string>* models) {
  NetCheck c;
  std::vector<std::string> words = network_words(lat);
  if (!dict) return c;
  std::set<std::string> have;
  if (models) have.insert(models->begin(), models->end());
  std::set<std::string> missing_units;
  for (const auto& w : words) {
    const auto* prons = dict->find(w);
    if (!prons) {
      c.words_missing.push_back(w);
      continue;
    }
    if (!models) continue;
    for (const auto& p : *prons)
      for (const auto& u : p.units)
        if (!have.count(u)) missing_units.insert(u);
  }
  c.units_missing.assign(missing_units.begin(), missing_units.end());
  return c;
}

std::string format_check(const NetCheck& c) {
  std::string out;
  for (const auto& w : c.words_missing) out += "word not in dictionary: " + w + "\n";
  for (const auto& u : c.units_missing) out += "unit not in HMM list: " + u + "\n";
  if (c.ok()) out += "network, dictionary and HMM list are consistent\n";
  return out;
}

}  // namespace ghtk
