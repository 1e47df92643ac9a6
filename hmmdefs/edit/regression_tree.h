// HHEd's RC (HTK's RegClassesCommand): a binary regression class tree over
// the Gaussians of a set, grown by splitting the worst-scoring leaf in two
// (means perturbed by +-0.2 variances, then re-clustered by Euclidean
// distance of the means until the occupation-weighted distance settles),
// each Gaussian's statistics made from its mean, variance, weight and its
// state's LS occupation. Components of the non-speech streams given go to
// a leaf of their own under the root. Written as HTK writes the ~r tree
// and ~b base-class macro files.
#pragma once
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

struct RegComponent {
  std::string hmm;  // physical model name
  int state = 0, stream = 0, mix = 0;
  const MixPdf* pdf = nullptr;
};

struct RegNode {
  int index = 0;              // HTK's node number, 1 = root
  std::vector<int> children;  // positions in RegressionTree::nodes
  std::vector<int> comps;     // leaves: positions in RegressionTree::comps
};

struct RegressionTree {
  std::vector<RegComponent> comps;
  std::vector<RegNode> nodes;  // in creation order; nodes[0] is the root
  int num_nodes = 0;           // largest node index
};

// HtkError 2673 for a set that is not continuous. Prints HTK's trace
// (splits at -T 1, "No more nodes to split..") and warning 2671 for
// components without statistics.
RegressionTree build_regression_tree(const HmmSet& hs,
                                     const std::unordered_map<const StateInfo*, float>& occ,
                                     const std::unordered_set<const StreamElem*>& non_speech,
                                     int max_terminals, Reporter& rep);

// The ~r file: tree macro `tree_name` naming base classes `base_name`.
std::string format_regression_tree(const RegressionTree& t, const std::string& tree_name,
                                   const std::string& base_name);
// The ~b file (MIXBASE classes, one per leaf, components named
// model.state[i].mix[m], with .stream[s] when the set has several).
std::string format_base_classes(const RegressionTree& t, const std::string& base_name,
                                const std::string& mmf_id_mask, bool single_stream);

}  // namespace ghtk
