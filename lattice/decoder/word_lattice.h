// The word lattice a decoder leaves at the end of an utterance (HTK's
// Lattice as HRec's CreateLattice makes it from the word-end records):
// nodes are word ends, arcs are words with their acoustic, LM and
// pronunciation scores and (with -f / -m) their state or model alignment.
// Nodes and arcs are in HTK's creation order, which decides ties in the
// N-best search and the order of the lattice file.
//
// Paths through it are read out as WordArcs, the words a label file lists.
#pragma once
#include <string>
#include <vector>

#include "htkio/dict/dict.h"

namespace ghtk {

// One state or model segment of a word (HTK LAlign).
struct AlignSeg {
  int state = 0;     // HTK state number (2..N-1), or -1 for a model segment
  int hmm = -1;      // model index
  int frames = 0;    // duration in frames
  double like = 0;   // log likelihood of the segment
};

// A pronunciation of a real word: HTK gives no word penalty to !NULL
// (nor to no word at all).
inline bool is_real_word(const Pronunciation* p) { return p && p->word != "!NULL"; }

struct LatticeNode {
  int frame = 0;                        // the word boundary's time, in frames
  bool has_word = true;                 // false: lattice start and end (no word at all)
  const Pronunciation* pron = nullptr;  // nullptr with has_word: a !NULL node
  int variant = 1;                      // pronunciation number (SLF v=)
  std::string tag;                      // SLF s= of the network node
  double score = 0;                     // best path score at the node
  bool is_word() const { return is_real_word(pron); }
};

struct LatticeArc {
  int start = 0, end = 0;
  float aclike = 0, lmlike = 0, prlike = 0;  // lmlike unscaled; prlike unscaled log
  std::vector<AlignSeg> align;
};

struct WordLattice {
  std::vector<LatticeNode> nodes;  // node 0 is the start
  std::vector<LatticeArc> arcs;
  float lm_scale = 1, word_pen = 0, pr_scale = 1, ac_scale = 1;

  // HTK's LArcTotLike: the arc's total log score (no penalty for arcs into
  // nodes without a real word).
  double total_like(const LatticeArc& a) const;
};

// One word of a path through the lattice: the word, where it starts and
// ends and its scores. A path's last arc leads to the lattice end and
// carries no word (pron == nullptr, is_final).
struct WordArc {
  const Pronunciation* pron = nullptr;  // nullptr: !NULL or the end
  bool is_final = false;
  int start_frame = 0, end_frame = 0;
  double aclike = 0;   // acoustic log likelihood
  double lmlike = 0;   // unscaled LM log probability of the arcs crossed
  double prlike = 0;   // log pronunciation probability
  std::vector<AlignSeg> align;  // in time order (with -f / -m)
};

// The words of a path (arc indices in time order).
std::vector<WordArc> path_arcs(const WordLattice& lat, const std::vector<int>& path);

// The path HVite reports in its log: from the start, each node's first
// (oldest) arc, to a node without successors. For a decoder lattice it is
// the best token's history.
std::vector<int> first_arc_path(const WordLattice& lat);

// The n best distinct word sequences from the lattice start to its end, as
// HTK's TranscriptionFromLattice finds them (A* search over the lattice,
// sequences that differ only in their !NULL nodes count as distinct).
// Each is a list of arc indices in time order. Throws HtkError 8522 when
// no route reaches the end.
std::vector<std::vector<int>> best_paths(const WordLattice& lat, int n);

}  // namespace ghtk
