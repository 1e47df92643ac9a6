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

// HTK reads a word network against a vocabulary: the first word (sub-
// lattices first, as their definitions come first in the file, then the
// nodes in order) missing from dict raises 8251 "ReadLattice: Word W not in
// dict". HVite, HSGen and HBuild all read their networks so.
void require_words_in_dict(const Lattice& lat, const Dictionary& dict);

// The report GNet check prints, one problem a line.
std::string format_check(const NetCheck& c);

}  // namespace ghtk
