// HTK reads a word network against a vocabulary: HVite, HSGen and HBuild
// all reject a network word the dictionary does not define while reading.
#pragma once
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

// The first word missing from dict (sub-lattices first, as their
// definitions come first in the file, then the nodes in order) raises 8251
// "ReadLattice: Word W not in dict", followed by " (network N, dictionary
// D)" when the files are named (HTK names neither).
void require_words_in_dict(const Lattice& lat, const Dictionary& dict,
                           const std::string& net_file = "", const std::string& dict_file = "");

}  // namespace ghtk
