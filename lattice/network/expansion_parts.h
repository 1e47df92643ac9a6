// What the context-free / word-internal builder (network.cpp) and the
// cross-word builder (cross_word_network.cpp) share: the pronunciation
// instances of a lattice node, FACTORLM's shares, and the last steps that
// put each node's links in HTK's order.
#pragma once
#include <string>
#include <vector>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/network/network.h"

namespace ghtk {

// One pronunciation instance of a lattice node (HTK's PronHolder input).
struct PronVariant {
  const Pronunciation* pron = nullptr;  // nullptr: a !NULL node
  int pron_num = 1;                     // its number among its word's
  std::vector<std::string> units;       // with the ADDSILPHONES changes
};

// HTK rejects a lattice word missing from the dictionary while reading it.
void check_lattice_words(const Lattice& lat, const Dictionary& dict);

// The instances of lattice node ln as HTK's InitPronHolders makes them, in
// its (reverse) order; duplicates dropped are added to *duplicates.
std::vector<PronVariant> node_variants(const SlfNode& ln, const Dictionary& dict,
                                       const NetworkOptions& opt, int* duplicates);

// LM scores on the arcs, and (FACTORLM) the share of each node moved into
// its words, single precision as HTK keeps them.
struct LmShares {
  std::vector<float> arc, node;
};
LmShares share_lm(const Lattice& lat, const NetworkOptions& opt);

// Copies the pending links into the network's one array, links to nodes
// crossed in no time first (HTK's pairwise swaps), and marks the HMM nodes
// whose exit reaches a word end in no time.
void finish_links(Network& net, std::vector<std::vector<NetLink>>& pending);

}  // namespace ghtk
