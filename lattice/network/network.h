// The recognition network HVite decodes: a word network (SLF) expanded
// with a dictionary into HMM nodes and word-end nodes, as HTK's HNet
// ExpandWordNet builds it.
//
// Context-free and word-internal networks (here; the models of a
// pronunciation chosen by model_contexts.h), layout per lattice node and
// pronunciation: a chain of HMM nodes, one per
// unit, ending in a word-end node; a !NULL lattice node is a word-end node
// alone. Word-end nodes link to the first HMM node (or word-end node) of
// every pronunciation of every successor, with the arc's LM log
// probability. A network-initial node links to the pronunciations of the
// lattice start node, the lattice end node's word-end links to a final
// node. The order of nodes and links follows HTK (pronunciations in reverse
// dictionary order, links in arc order, then moved so that links to nodes
// a token crosses in the same frame come first), because the decoder's
// propagation order, and so its tie-breaking, follows it. Cross-word
// networks: cross_word_network.h.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

// What the network needs to know about a model: its HMM index in the
// caller's model table and whether it has an entry-to-exit (tee)
// transition. Returns false if the unit has no model.
using ModelLookup = std::function<bool(const std::string& unit, int* hmm, bool* tee)>;

struct NetNode {
  enum Kind { Hmm, Word } kind = Word;
  bool tr0 = false;  // a token can cross it within a frame (word-end or tee HMM)
  bool wd0 = false;  // HMM whose exit reaches a word-end in the same frame
  int hmm = -1;      // model index (Hmm nodes)
  const Pronunciation* pron = nullptr;  // Word nodes; nullptr for !NULL
  int pron_num = 1;                     // pron's number among its word's (SLF v=)
  std::string tag;                      // SLF s= of the lattice node
  int first_link = 0, num_links = 0;
  int lattice_node = -1;                // SLF node it came from (-1: initial/final)
};

struct NetLink {
  int node;
  float like;  // LM log probability (natural log), scaled by the decoder
};

struct Network {
  std::vector<NetNode> nodes;
  std::vector<NetLink> links;
  int initial = -1, final = -1;
  int duplicate_prons = 0;  // pronunciation instances dropped as duplicates (HTK warns)
  // Pronunciations (number, word) made of tee models only, one per
  // instance in the network: a token can cross them in no time (HTK warns).
  std::vector<std::pair<int, std::string>> tee_words;
  // The counts HVite reports ("Created network with N nodes / L links").
  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_links() const { return static_cast<int>(links.size()); }
  const NetLink* links_of(const NetNode& n) const { return links.data() + n.first_link; }
};

// HTK's HNET expansion settings.
struct NetworkOptions {
  bool remove_duplicate_prons = true;  // HNET: REMDUPPRON
  // HNET: FACTORLM: the best LM score into each word moves from the word
  // links onto the links inside the word, in equal parts per model, so
  // that it counts earlier for pruning.
  bool factor_lm = false;
  // HNET: ADDSILPHONES: units stripped from the end of a pronunciation,
  // and units added to it (one variant each; "" adds nothing).
  std::vector<std::string> strip_units, add_units;
  // Context expansion (model_contexts.h, context_network.h).
  bool force_cxt_exp = false;     // FORCECXTEXP: expand even a closed dictionary
  bool allow_cxt_exp = true;      // ALLOWCXTEXP: look for context-dependent names
  bool allow_xwrd_exp = false;    // ALLOWXWRDEXP: contexts across word ends
  bool force_left_bi = false;     // FORCELEFTBI: l-p names only
  bool force_right_bi = false;    // FORCERIGHTBI: p+r names only
  bool cf_word_boundary = true;   // CFWORDBOUNDARY: word-internal: CF phones end contexts
  static NetworkOptions from_config(const Config& cfg);
};

// The models an expansion may use: the lookup of a logical name, and for
// context expansion the logical names of the HMM list and the names in the
// order HTK first saw them (HMM list lines, then the dictionary), which
// numbers the contexts. Without logical names every unit is its own model.
struct ModelCatalog {
  ModelLookup lookup;
  std::vector<std::string> logical;
  std::vector<std::string> label_order;
};

// Expands lat with dict as HTK's ExpandWordNet: context free when the
// dictionary's units are all models (unless FORCECXTEXP), else with
// word-internal contexts, or cross-word ones with ALLOWXWRDEXP when the
// word-internal names do not cover the dictionary. Errors as HTK: a word
// missing from the dictionary (8251 "ReadLattice: Word X not in dict"), a
// unit without a model (8231 "GetHCIModel: Cannot find hmm [l-]X[+r]"),
// no start or end node (8252), contexts that cannot be built (8230).
// A dictionary entry for !NULL with units is used as a real word.
Network expand_network(const Lattice& lat, const Dictionary& dict, const ModelCatalog& models,
                       const NetworkOptions& opt = {});
// Context free: every unit must be a model.
Network expand_network(const Lattice& lat, const Dictionary& dict, const ModelLookup& models,
                       const NetworkOptions& opt = {});

// The word network of a transcription for forced alignment (HTK's
// LatticeFromLabels): a chain of the words, with `boundary` (if not empty)
// added at both ends. Throws HtkError 8220 for a word not in the dictionary.
Lattice lattice_from_words(const std::vector<std::string>& words, const std::string& boundary,
                           const Dictionary& dict);

}  // namespace ghtk
