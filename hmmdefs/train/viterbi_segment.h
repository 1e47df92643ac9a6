// HInit's Viterbi alignment of one segment to one model: the best state
// sequence through the emitting states (entry and exit included), and
// for each frame the Gaussian of its state that scores it best. Kept in
// HTK's single-precision arithmetic, with its tie rule (the first best
// predecessor, lowest state number, wins).
#pragma once
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/segment_store.h"

namespace ghtk {

struct Alignment {
  std::vector<int> state;               // per frame: state index 1..N-2 (0-based model numbering)
  std::vector<std::vector<int>> mix;    // [stream][frame]: mixture 0-based
  float log_prob = 0.0f;
};

// Reusable work space, so repeated alignments allocate nothing.
class ViterbiAligner {
 public:
  ViterbiAligner(const HmmDef& hmm, const std::vector<int>& swidth);
  // Aligns segment seg of store (frames 0..T-1). Throws HtkError 2126
  // ("ViterbiAlign: No path found in %d'th segment", 1-based) when no path
  // reaches the exit.
  void align(const SegmentStore& store, int seg, Alignment& out);

 private:
  const HmmDef& hmm_;
  std::vector<int> swidth_, offsets_;
  int n_;                          // states incl. entry/exit
  std::vector<float> last_, cur_;  // log probs per state
  std::vector<short> back_;        // [t * n + state]
};

}  // namespace ghtk
