// Word-network queries shared by the tools and tests: the language a
// network accepts (enumerated up to a length), acceptance of one word
// sequence, and flattening of sub-lattices (L= nodes).
#pragma once
#include <set>
#include <string>
#include <vector>

#include "htkio/slf/slf.h"

namespace ghtk {

using WordSeq = std::vector<std::string>;

// Replaces every L= node by a copy of its sub-lattice (recursively), as
// HTK's ExpandMultiLevelLattice does: the result has no sub-lattices.
// Throws HtkError 8253 on undefined or recursive sub-lattices.
Lattice expand_sublattices(const Lattice& lat);

// Every word sequence (!NULL nodes skipped) of at most max_len words on a
// path from the start node to the end node. Sub-lattices are expanded.
std::set<WordSeq> word_sequences(const Lattice& lat, size_t max_len);

// Whether some start-to-end path spells exactly words.
bool accepts(const Lattice& lat, const WordSeq& words);

// The distinct words on the nodes (no !NULL), sorted.
std::vector<std::string> network_words(const Lattice& lat);

}  // namespace ghtk
