// HHEd's decision-tree state clustering (TB with QS questions, RO's
// outlier threshold, ST's trees file, AU's synthesis of unseen models), as
// HTK 3.4.1 does it: single-Gaussian diagonal states of stream 1, their
// statistics rebuilt from the means, variances and state occupations (LS),
// every sum and log likelihood in HTK's single precision and order.
#pragma once
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

struct TreeQuestion {
  std::string name;
  std::vector<std::string> patterns;            // HTK's order (last written first)
  std::unordered_set<const HmmDef*> models;     // the models its item list named
  bool matches(const std::string& model_name) const;
};

struct TreeNode {
  int quest = -1;             // question splitting it (-1: leaf)
  int yes = -1, no = -1;      // children
  int parent = -1;
  int snum = -1;              // split number (-1: never split)
  std::string macro;          // leaves: the ~s macro of its tied states
  float occ = 0, t_prob = 0, s_prob = 0;
  int prev = -1, next = -1;   // chain of leaves
  std::vector<int> clist;     // cluster items, in HTK's list order
};

struct DecisionTree {
  std::string base;           // base phone
  int state = 0;              // HTK state number
  int size = 0;               // number of splits
  std::vector<TreeNode> nodes;  // node 0 is the root
};

// The patterns of a question's item list "{ a,b,... }" in HTK's order (the
// last first). HtkError 2660 when they are not separated by commas.
std::vector<std::string> question_patterns(const std::string& item_list);

class TreeClustering {
 public:
  // QS: HtkError 2661 for a repeated name.
  void add_question(TreeQuestion q);
  bool has_questions() const { return !questions_.empty(); }
  bool has_trees() const { return !trees_.empty(); }
  // LS: state occupations (the last value for a shared state).
  void set_occupation(const StateInfo* s, float occ) { occ_[s] = occ; }
  void set_outlier_threshold(float t) { outlier_ = t; }
  const std::unordered_map<const StateInfo*, float>& occupations() const { return occ_; }
  float outlier_threshold() const { return outlier_; }
  // TB thresh macro_root {items}: one tree for the items (the same state
  // of models of one base phone); its leaves' states are tied to macros
  // macro_root1.. and, with use_leaf_stats, get the leaves' statistics.
  void build(HmmSet& hs, const ItemList& items, float thresh, const std::string& macro_root,
             bool use_leaf_stats, Reporter& rep);
  // ST: HTK's trees file (questions, then the trees).
  std::string format_trees() const;
  // LT: questions (patterns only) and trees from a trees file; the leaves'
  // macros must be in hs. HtkError 2660/2661 on a malformed file.
  void load_trees(const std::string& text, const HmmSet& hs);
  // AU: the models of `list` become the set's: those it has as they are,
  // the others made by passing their names down the trees. HtkError 2662
  // when a tree or a model of the same base phone is missing.
  void add_unseen(HmmSet& hs, const std::vector<HmmListEntry>& list, Reporter& rep) const;

 private:
  struct Acc {
    std::vector<float> sum, sqr;
    float occ = 0;
  };
  struct Cluster;
  const StateInfo* state_of(const Item& it) const { return it.hmm->states[it.state - 1].get(); }

  std::vector<TreeQuestion> questions_;
  std::vector<DecisionTree> trees_;
  std::unordered_map<const StateInfo*, float> occ_;
  float outlier_ = -1.0f;
  int total_items_ = 0, total_clust_ = 0;
};

}  // namespace ghtk
