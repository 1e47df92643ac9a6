// Consistency checks between a word network, a dictionary and an HMM
// list: which network words have no pronunciation, and which units of
// those pronunciations have no model.
#pragma once
#include <string>
#include <vector>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

struct NetCheck {
  std::vector<std::string> words_missing;  // network words not in the dictionary
  std::vector<std::string> units_missing;  // units of used words not in the HMM list
  bool ok() const { return words_missing.empty() && units_missing.empty(); }
};

// dict or models may be null to skip that check.
NetCheck check_network(const Lattice& lat, const Dictionary* dict,
                       const std::vector<std::string>* models);

// The report GNet check prints, one problem a line.
std::string format_check(const NetCheck& c);

}  // namespace ghtk
