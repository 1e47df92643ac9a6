#include "hmmdefs/edit/regression_tree.h"

#include <cmath>

#include "hmmdefs/edit/edit_trace.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr int kMaxIterations = 500;  // HTK's MAX_ITER
constexpr int T_CLUSTERS = 0x100;

// A Gaussian's statistics: occupation-scaled mean and mean square (float,
// as HTK keeps them).
struct CompStats {
  std::vector<float> sum, sqr;
  float occ = 0;
};

// A node's cluster: its components and their average.
struct Cluster {
  std::vector<float> mean, covar;
  float score = 0, occ = 0;
  int n = 0, index = -1;
  std::vector<int> list;
};

float distance(const std::vector<float>& a, const std::vector<float>& b) {
  float dist = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    float x = a[k] - b[k];
    x *= x;
    dist += x;
  }
  return static_cast<float>(std::sqrt(static_cast<double>(dist)));
}

class TreeBuilder {
 public:
  TreeBuilder(const HmmSet& hs, Reporter& rep) : hs_(hs), rep_(rep), vsize_(hs.opts.swidth[0]) {}

  RegressionTree build(const std::unordered_map<const StateInfo*, float>& occ,
                       const std::unordered_set<const StreamElem*>& non_speech, int max_terminals);

 private:
  void collect(const std::unordered_map<const StateInfo*, float>& occ,
               const std::unordered_set<const StreamElem*>& non_speech, std::vector<int>& speech,
               std::vector<int>& other);
  void add_stats(const StateInfo& si, float occ);
  int new_node(Cluster c, int parent);
  void distribution(Cluster& c);
  float score(const Cluster& c) const;
  int best_terminal(int node, float& best_score, int best) const;
  void assign(const std::vector<int>& list, Cluster& c1, Cluster& c2);
  void cluster_children(const Cluster& parent, Cluster& c1, Cluster& c2);
  void split_children(const std::vector<int>& list, Cluster& c1, Cluster& c2);
  int grow(int max_terminals, bool non_speech_node);
  const std::vector<float>& mean_of(int c) const { return comps_[c].pdf->mean->v; }

  const HmmSet& hs_;
  Reporter& rep_;
  int vsize_;
  std::vector<RegComponent> comps_;
  std::unordered_map<const MixPdf*, CompStats> stats_;
  std::vector<const CompStats*> comp_stats_;
  std::vector<Cluster> clusters_;
  std::vector<RegNode> nodes_;
};

// HTK's InitTreeAccs: stream 1 of a state, once per Gaussian, only for
// states with a positive occupation.
void TreeBuilder::add_stats(const StateInfo& si, float occ) {
  for (const MixtureElem& me : si.streams[0].mix) {
    const MixPdf* mp = me.pdf.get();
    if (stats_.count(mp) || !(occ > 0.0f)) continue;
    CompStats& a = stats_[mp];
    const float x = occ * me.weight;
    a.occ = x;
    a.sum.resize(vsize_);
    a.sqr.resize(vsize_);
    for (int k = 0; k < vsize_; ++k) {
      const float m = mp->mean->v[k], v = mp->var ? mp->var->v[k] : 0.0f;
      a.sum[k] = m * x;
      a.sqr[k] = (v + m * m) * x;
    }
  }
}

// HTK's scan over distinct states, streams and Gaussians, sorting each
// Gaussian into the speech or the non-speech list.
void TreeBuilder::collect(const std::unordered_map<const StateInfo*, float>& occ,
                          const std::unordered_set<const StreamElem*>& non_speech,
                          std::vector<int>& speech, std::vector<int>& other) {
  std::unordered_set<const StateInfo*> seen_states;
  std::unordered_set<const MixPdf*> seen_pdfs;
  for (const HmmDef* h : hs_.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo& si = *h->states[i];
      if (!seen_states.insert(&si).second) continue;
      auto o = occ.find(&si);
      add_stats(si, o == occ.end() ? 0.0f : o->second);
      for (size_t s = 0; s < si.streams.size(); ++s) {
        const StreamElem& se = si.streams[s];
        std::vector<int>& list = non_speech.count(&se) ? other : speech;
        for (int m = 0; m < se.num_mix(); ++m) {
          const MixPdf* mp = se.mix[m].pdf.get();
          if (!seen_pdfs.insert(mp).second) continue;
          list.push_back(static_cast<int>(comps_.size()));
          comps_.push_back({h->name, i + 1, static_cast<int>(s) + 1, m + 1, mp});
        }
      }
    }
  for (const RegComponent& c : comps_) {
    auto it = stats_.find(c.pdf);
    comp_stats_.push_back(it == stats_.end() ? nullptr : &it->second);
  }
}

// HTK's CalcClusterDistribution.
void TreeBuilder::distribution(Cluster& c) {
  std::vector<float> sum(vsize_, 0.0f), sqr(vsize_, 0.0f);
  float occ = 0;
  for (int i : c.list) {
    const CompStats* a = comp_stats_[i];
    if (!a) {
      rep_.warning(2671, strf("CalcClusterDistribution: Accumulates are non existant for hmm %s",
                              comps_[i].hmm.c_str()));
      continue;
    }
    for (int k = 0; k < vsize_; ++k) sum[k] += a->sum[k], sqr[k] += a->sqr[k];
    occ += a->occ;
  }
  c.mean.resize(vsize_);
  c.covar.resize(vsize_);
  for (int k = 0; k < vsize_; ++k) {
    c.mean[k] = sum[k] / occ;
    c.covar[k] = (sqr[k] - sum[k] * sum[k] / occ) / occ;
  }
  c.occ = occ;
}

// HTK's CalcNodeScore: occupation-weighted distance of the means.
float TreeBuilder::score(const Cluster& c) const {
  float s = 0;
  for (int i : c.list)
    if (const CompStats* a = comp_stats_[i]) s += distance(mean_of(i), c.mean) * a->occ;
  return s;
}

int TreeBuilder::new_node(Cluster c, int parent) {
  const int pos = static_cast<int>(nodes_.size());
  nodes_.push_back({c.index, {}, {}});
  clusters_.push_back(std::move(c));
  if (parent >= 0) nodes_[parent].children.push_back(pos);
  return pos;
}

// HTK's FindBestTerminal: the leaf of highest score with more than three
// components per dimension.
int TreeBuilder::best_terminal(int node, float& best_score, int best) const {
  if (!nodes_[node].children.empty()) {
    for (int ch : nodes_[node].children) best = best_terminal(ch, best_score, best);
    return best;
  }
  const Cluster& c = clusters_[node];
  if (best_score < c.score && c.n > vsize_ * 3) best_score = c.score, best = node;
  return best;
}

// HTK's CalcDistance: one re-estimation of the two children's means.
void TreeBuilder::assign(const std::vector<int>& list, Cluster& c1, Cluster& c2) {
  std::vector<float> sum1(vsize_, 0.0f), sum2(vsize_, 0.0f);
  c1.score = c2.score = 0;
  c1.occ = c2.occ = 0;
  for (int i : list) {
    const float d1 = distance(mean_of(i), c1.mean), d2 = distance(mean_of(i), c2.mean);
    const CompStats* a = comp_stats_[i];
    if (!a) continue;
    Cluster& c = d1 < d2 ? c1 : c2;
    std::vector<float>& sum = d1 < d2 ? sum1 : sum2;
    c.occ += a->occ;
    c.score += a->occ * (d1 < d2 ? d1 : d2);
    for (int k = 0; k < vsize_; ++k) sum[k] += a->sum[k];
  }
  for (int k = 0; k < vsize_; ++k) {
    c1.mean[k] = sum1[k] / c1.occ;
    c2.mean[k] = sum2[k] / c2.occ;
  }
}

// HTK's CreateChildNodes: the components go to the nearer mean. A child
// that gets none keeps its previous list, as HTK's does.
void TreeBuilder::split_children(const std::vector<int>& list, Cluster& c1, Cluster& c2) {
  std::vector<int> l1, l2;
  for (int i : list)
    (distance(mean_of(i), c1.mean) < distance(mean_of(i), c2.mean) ? l1 : l2).push_back(i);
  c1.n = static_cast<int>(l1.size());
  c2.n = static_cast<int>(l2.size());
  if (!l1.empty()) c1.list = std::move(l1);
  if (!l2.empty()) c2.list = std::move(l2);
  distribution(c1);
  distribution(c2);
  c1.score = score(c1);
  c2.score = score(c2);
}

// HTK's ClusterChildren.
void TreeBuilder::cluster_children(const Cluster& parent, Cluster& c1, Cluster& c2) {
  const float thresh = 1.0e-12f;
  float old_d = 0, new_d = 0;
  int iter = 0;
  do {
    if (++iter >= kMaxIterations) break;
    assign(parent.list, c1, c2);
    const float d = (c1.score + c2.score) / (c1.occ + c2.occ);
    old_d = iter == 1 ? d + thresh + 1 : new_d;
    new_d = d;
    if (rep_.tracing(T_CLUSTERS)) {
      if (iter == 1) rep_.printf("Iteration %d: Distance = %e\n", iter, new_d);
      else rep_.printf("Iteration %d: Distance = %e, Delta = %e\n", iter, new_d, old_d - new_d);
    }
  } while ((old_d - new_d) > thresh);
  if (rep_.tracing(T_CLUSTERS))
    rep_.printf("Cluster 1: Score %e, Occ %e\t Cluster 2: Score %e, Occ %e\n", c1.score, c1.occ,
                c2.score, c2.occ);
  split_children(parent.list, c1, c2);
}

// HTK's BuildRegClusters: returns the largest node index.
int TreeBuilder::grow(int max_terminals, bool non_speech_node) {
  int index = non_speech_node ? 4 : 2;
  Cluster c1, c2;
  for (int k = index / 2; k < max_terminals; ++k) {
    float best = 0.0f;
    const int t = best_terminal(0, best, 0);
    if ((k > 1 || best == 0.0f) && t == 0) {
      rep_.print("No more nodes to split..\n");
      rep_.flush();
      break;
    }
    const Cluster& r = clusters_[t];
    if (rep_.tracing(T_BID)) rep_.printf("Splitting Node %d, score %e\n", r.index, best);
    c1.mean = c2.mean = r.mean;
    c1.covar = c2.covar = r.covar;
    for (int d = 0; d < vsize_; ++d) {
      c1.mean[d] += 0.2f * c1.covar[d];
      c2.mean[d] += -0.2f * c2.covar[d];
    }
    const Cluster parent = r;
    cluster_children(parent, c1, c2);
    c1.index = index++;
    new_node(c1, t);
    c2.index = index++;
    new_node(c2, t);
  }
  return index - 1;
}

RegressionTree TreeBuilder::build(const std::unordered_map<const StateInfo*, float>& occ,
                                  const std::unordered_set<const StreamElem*>& non_speech,
                                  int max_terminals) {
  if (vsize_ <= 0) raise(2673, strf("InitRegTree: Problem with vector Size = %d", vsize_));
  if (hs_.kind == HSetKind::Discrete)
    raise(2673, "InitRegTree: Can only resize continuous featured systems");
  std::vector<int> speech, other;
  collect(occ, non_speech, speech, other);
  Cluster sp;
  sp.list = speech;
  sp.n = static_cast<int>(speech.size());
  distribution(sp);
  sp.score = score(sp);
  if (!other.empty()) {
    Cluster root, ns;
    root.index = 1;
    root.mean.assign(vsize_, 0.0f);
    root.covar.assign(vsize_, 0.0f);
    new_node(root, -1);
    ns.index = 2;
    ns.list = other;
    ns.n = static_cast<int>(other.size());
    distribution(ns);
    ns.score = score(ns);
    new_node(ns, 0);
    sp.index = 3;
    new_node(sp, 0);
  } else {
    sp.index = 1;
    new_node(sp, -1);
  }
  RegressionTree t;
  t.num_nodes = grow(max_terminals, !other.empty());
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].children.empty()) nodes_[i].comps = clusters_[i].list;
  t.comps = std::move(comps_);
  t.nodes = std::move(nodes_);
  return t;
}

// Node positions by HTK node index (1-based; 0 unused).
std::vector<const RegNode*> by_index(const RegressionTree& t) {
  std::vector<const RegNode*> v(t.num_nodes + 1, nullptr);
  for (const RegNode& n : t.nodes)
    if (n.index >= 0 && n.index <= t.num_nodes) v[n.index] = &n;
  return v;
}

}  // namespace

RegressionTree build_regression_tree(const HmmSet& hs,
                                     const std::unordered_map<const StateInfo*, float>& occ,
                                     const std::unordered_set<const StreamElem*>& non_speech,
                                     int max_terminals, Reporter& rep) {
  TreeBuilder b(hs, rep);
  return b.build(occ, non_speech, max_terminals);
}

std::string format_regression_tree(const RegressionTree& t, const std::string& tree_name,
                                   const std::string& base_name) {
  std::string out = "~r " + rewrite_string(tree_name, '"') + "\n<BASECLASS>~b " +
                    rewrite_string(base_name, '"') + "\n";
  int leaves = 0;
  for (const RegNode* n : by_index(t)) {
    if (!n) continue;
    if (n->children.empty()) {
      out += strf("<TNODE> %d 1 %d\n", n->index, ++leaves);
      continue;
    }
    out += strf("<NODE> %d 2 ", n->index);
    for (int ch : n->children) out += strf("%d ", t.nodes[ch].index);
    out += "\n";
  }
  return out;
}

std::string format_base_classes(const RegressionTree& t, const std::string& base_name,
                                const std::string& mmf_id_mask, bool single_stream) {
  std::vector<const RegNode*> nodes = by_index(t);
  int leaves = 0;
  for (const RegNode* n : nodes) leaves += n && n->children.empty() ? 1 : 0;
  std::string out = "~b " + rewrite_string(base_name, '"') + "\n<MMFIDMASK> " + mmf_id_mask +
                    "\n<PARAMETERS> MIXBASE\n<NUMCLASSES> " + std::to_string(leaves) + "\n";
  int cls = 0;
  for (const RegNode* n : nodes) {
    if (!n || !n->children.empty()) continue;
    out += strf("<CLASS> %d {", ++cls);
    for (size_t i = 0; i < n->comps.size(); ++i) {
      const RegComponent& c = t.comps[n->comps[i]];
      if (i > 0) out += ",";
      if (single_stream) out += strf("%s.state[%d].mix[%d]", c.hmm.c_str(), c.state, c.mix);
      else out += strf("%s.state[%d].stream[%d].mix[%d]", c.hmm.c_str(), c.state, c.stream, c.mix);
    }
    out += "}\n";
  }
  return out;
}

}  // namespace ghtk
