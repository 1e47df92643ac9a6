#include "lattice/network/cross_word_network.h"

#include <algorithm>
#include <map>
#include <utility>
#include <tuple>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "lattice/network/expansion_parts.h"

namespace ghtk {

namespace {

constexpr int kNone = -1;  // no such context
constexpr int kSeen = -2;  // context seen, its node not made yet

using Model = ModelContexts::Model;

// A pronunciation instance with its contexts (HTK's PronHolder).
struct Inst {
  int li = -1;  // lattice node
  PronVariant var;
  float fct = 0.0f;  // FACTORLM share per model
  int ic = -1, fc = -1;  // first and last context of the word
  bool fci = false;      // last model independent of the right context
  bool tee = false;
  int clen = 0;  // units that define a context
  std::vector<int> lc, rc;  // per context: first node / word end (or kNone, kSeen)
  int size() const { return static_cast<int>(var.units.size()); }
  const std::string& unit(int k) const { return var.units[k]; }
};

// A model made for a word's first or last phone, with the last node of
// the context-free copies after it.
struct Made {
  int node, tail, hmm;
};

class CrossBuilder {
 public:
  CrossBuilder(const Lattice& lat, const Dictionary& dict, const ModelContexts& m,
               const NetworkOptions& opt)
      : lat_(lat), dict_(dict), m_(m), opt_(opt), xc_(m.cross()) {}

  Network build() {
    lm_ = share_lm(lat_, opt_);
    find_ends();
    int nulls = 0;
    for (int i = 0; i < static_cast<int>(lat_.nodes.size()); ++i) nulls += make_instances(i);
    if (nulls > 0) set_null_contexts();
    cross_word_links(false);
    for (const auto& ids : by_node_)
      for (int id : ids)
        if (insts_[id].size() > 0) build_models(insts_[id]);
    cross_word_links(true);
    initial_final();
    finish_links(net_, pending_);
    return std::move(net_);
  }

 private:
  // ---- nodes and links ----
  int new_node(NetNode n) {
    net_.nodes.push_back(std::move(n));
    pending_.emplace_back();
    return static_cast<int>(net_.nodes.size()) - 1;
  }
  int hmm_node(const Model& m, int li) {
    NetNode h;
    h.kind = NetNode::Hmm;
    h.hmm = m.hmm;
    h.tr0 = m.tee;
    h.lattice_node = li;
    return new_node(h);
  }
  // A word-end node without a word: where the contexts of a one-phone word meet.
  int null_node(int li) {
    NetNode w;
    w.tr0 = true;
    w.lattice_node = li;
    return new_node(w);
  }
  void link(int from, int to, float like) { pending_[from].push_back({to, like}); }

  // HTK's FindWordNode: the word end of instance id for a context pair.
  int word_end(int id, int lc, int rc, bool create) {
    const auto key = std::make_tuple(id, lc, rc);
    auto it = words_.find(key);
    if (it != words_.end()) return it->second;
    const Inst& p = insts_[id];
    if (!create)
      raise(8291, strf("FindWordNode: Node %s[%d] %d not created",
                       p.var.pron ? p.var.pron->word.c_str() : "!NULL", p.var.pron_num,
                       4 + lc * 16 + rc * 16384));
    NetNode w;
    w.tr0 = true;
    w.pron = p.var.pron;
    w.pron_num = p.var.pron_num;
    w.tag = lat_.nodes[p.li].tag.value_or("");
    w.lattice_node = p.li;
    const int n = new_node(w);
    words_[key] = n;
    return n;
  }

  // ---- instances (InitPronHolders, NewPronHolder) ----
  void find_ends() {
    const size_t nn = lat_.nodes.size();
    has_pred_.assign(nn, 0);
    has_succ_.assign(nn, 0);
    preds_.assign(nn, {});
    succs_.assign(nn, {});
    for (size_t a = 0; a < lat_.links.size(); ++a) {
      const SlfLink& l = lat_.links[a];
      has_pred_[l.end] = has_succ_[l.start] = 1;
      preds_[l.end].push_back(l.start);
      succs_[l.start].push_back(l.end);
    }
    by_node_.assign(nn, {});
  }

  static std::string shown_name(const Inst& p) {
    const std::string& out = p.var.pron->output();
    return out.empty() ? p.var.pron->word : out;
  }

  int make_instances(int li) {
    int nulls = 0;
    for (PronVariant& var : node_variants(lat_.nodes[li], dict_, opt_, &net_.duplicate_prons)) {
      Inst p;
      p.li = li;
      p.var = std::move(var);
      p.lc.assign(xc_, kNone);
      p.rc.assign(xc_, kNone);
      const int n = p.size();
      if (n == 0) ++nulls;
      if (n > 0) describe(p);
      p.fct = n > 0 ? static_cast<float>(static_cast<double>(lm_.node[li]) / n) : 0.0f;
      const int id = static_cast<int>(insts_.size());
      insts_.push_back(std::move(p));
      by_node_[li].push_back(id);
      Inst& q = insts_[id];
      if (!has_pred_[li]) q.lc[0] = kSeen;
      if (!has_succ_[li]) q.rc[0] = word_end(id, n == 0 ? 0 : q.fc, 0, true);
    }
    return nulls;
  }

  void describe(Inst& p) {
    const int n = p.size();
    p.fc = m_.left_of(p.var.units, n, -1);
    p.ic = m_.right_of(p.var.units, -1, -1);
    for (int k = 0; k < n; ++k) p.clen += m_.context(p.unit(k)) >= 0 ? 1 : 0;
    if (p.clen == 0 || p.fc == -1 || p.ic == -1)
      raise(8230, strf("NewPronHolder: Every word must define some context [%s=%d/%d/%d]",
                       shown_name(p).c_str(), p.ic, p.clen, p.fc));
    p.fci = right_independent(p);
  }

  // HTK's IsRContextInd: the last context-defining model is the same
  // physical model for every right context.
  bool right_independent(const Inst& p) const {
    int i = p.size() - 1;
    while (i >= 0 && m_.context(p.unit(i)) < 0) --i;
    if (i >= 0) {
      const int lc = m_.left_of(p.var.units, i, -1);
      if (lc == -1) return m_.independent(p.unit(i));
      int hmm = -1;
      for (int j = 1; j < m_.num_contexts(); ++j) {
        const int cmp = m_.find(lc, p.unit(i), j).hmm;
        if (hmm == -1)
          hmm = cmp;
        else if (cmp != hmm)
          return false;
      }
      return true;
    }
    bool all_ci = true;
    for (int k = 0; k < p.size(); ++k) all_ci = all_ci && m_.independent(p.unit(k));
    if (all_ci) return true;
    raise(8290, "IsRContextInd: Context check not possible for " + shown_name(p));
  }

  // ---- contexts of !NULL words (SetNullContexts) ----
  void set_null_contexts() {
    bool pairs = false;
    for (const SlfLink& a : lat_.links)
      for (int l : by_node_[a.start])
        for (int r : by_node_[a.end]) {
          Inst &L = insts_[l], &R = insts_[r];
          if (L.size() == 0 && R.size() == 0) {
            pairs = true;
            L.fci = R.fci = true;
          } else if (R.size() == 0) {
            R.lc[L.fc] = kSeen;
          } else if (L.size() == 0) {
            L.rc[R.ic] = kSeen;
          }
        }
    if (!pairs) return;
    for (const auto& ids : by_node_)
      for (int id : ids) {
        if (insts_[id].size() != 0 || !insts_[id].fci) continue;
        null_contexts(id, true, 1);
        null_contexts(id, false, 1);
      }
  }

  // A !NULL word next to !NULL words takes on their contexts (left: the
  // words before it, right: after it).
  void null_contexts(int id, bool left, int depth) {
    if (depth > 10) raise(8232, "SetNullRecurse: Net probably has loop contain just !NULL");
    const int li = insts_[id].li;
    const auto& next = left ? preds_[li] : succs_[li];
    for (int o : next)
      for (int other : by_node_[o])
        if (insts_[other].size() == 0) null_contexts(other, left, depth + 1);
    for (int o : next)
      for (int other : by_node_[o]) {
        const Inst& q = insts_[other];
        if (q.size() != 0) continue;
        std::vector<int>& mine = left ? insts_[id].lc : insts_[id].rc;
        const std::vector<int>& theirs = left ? q.lc : q.rc;
        for (int c = 0; c < xc_; ++c)
          if (theirs[c] != kNone && mine[c] == kNone) mine[c] = kSeen;
      }
  }

  // ---- word ends and the links between words (ProcessCrossWordLinks) ----
  // First pass (!second): makes the word ends and notes the contexts;
  // second pass: links word ends to the next words' first models.
  void cross_word_links(bool second) {
    for (size_t a = 0; a < lat_.links.size(); ++a) {
      const SlfLink& arc = lat_.links[a];
      for (int l : by_node_[arc.start])
        for (int r : by_node_[arc.end]) {
          const bool lnull = insts_[l].size() == 0, rnull = insts_[r].size() == 0;
          const float like = lm_.arc[a];
          if (lnull && rnull)
            null_to_null(l, r, like, second);
          else if (rnull)
            word_to_null(l, r, !has_succ_[arc.end], like, second);
          else if (lnull)
            null_to_word(l, r, !has_pred_[arc.start], like, second);
          else
            word_to_word(l, r, like, second);
        }
    }
  }

  void null_to_null(int l, int r, float like, bool second) {
    for (int lc = 0; lc < xc_; ++lc) {
      if (insts_[l].lc[lc] == kNone || insts_[r].lc[lc] == kNone) continue;
      for (int rc = 0; rc < xc_; ++rc) {
        if (insts_[l].rc[rc] == kNone || insts_[r].rc[rc] == kNone) continue;
        const int w = word_end(l, lc, rc, !second);
        if (!second) continue;
        const bool last = !has_succ_[insts_[r].li];
        link(w, word_end(r, last ? 0 : lc, last ? 0 : rc, false), like);
      }
    }
  }

  void word_to_null(int l, int r, bool r_last, float like, bool second) {
    const int lc = r_last ? 0 : insts_[l].fc;
    const bool fci = insts_[l].fci;
    int w = fci ? word_end(l, lc, 0, !second) : -1;
    for (int rc = 0; rc < xc_; ++rc) {
      if (insts_[r].rc[rc] == kNone) continue;
      if (!fci) w = word_end(l, lc, rc, !second);
      if (second)
        link(w, word_end(r, lc, rc, false), like);
      else
        insts_[l].rc[rc] = w;
    }
  }

  void null_to_word(int l, int r, bool l_first, float like, bool second) {
    const int rc = l_first ? 0 : insts_[r].ic;
    for (int lc = 0; lc < xc_; ++lc) {
      if (insts_[l].lc[lc] == kNone) continue;
      const int w = word_end(l, lc, rc, !second);
      if (second)
        link(w, first_model(r, lc), like);
      else
        insts_[r].lc[lc] = kSeen;
    }
  }

  void word_to_word(int l, int r, float like, bool second) {
    const int lc = insts_[l].fc, rc = insts_[r].ic;
    const int w = word_end(l, lc, insts_[l].fci ? 0 : rc, !second);
    if (second) {
      link(w, first_model(r, lc), like);
    } else {
      insts_[l].rc[rc] = w;
      insts_[r].lc[lc] = kSeen;
    }
  }

  int first_model(int r, int lc) const {
    const int n = insts_[r].lc[lc];
    if (n < 0)
      raise(8291, strf("FindWordNode: Node %s[%d] %d not created",
                       insts_[r].var.pron ? insts_[r].var.pron->word.c_str() : "!NULL",
                       insts_[r].var.pron_num, 4 + lc * 16));
    return n;
  }

  // ---- the models of a word ----
  void build_models(Inst& p) {
    int first = 0, last = p.size() - 1;
    while (first < p.size() && m_.context(p.unit(first)) < 0) ++first;
    while (last >= 0 && m_.context(p.unit(last)) < 0) --last;
    p.tee = true;
    std::vector<int> chain = inner_models(p, first, last);
    if (p.clen == 1)
      one_phone_word(p, first);
    else
      word_ends(p, first, last, chain);
    if (p.tee) net_.tee_words.push_back({p.var.pron_num, p.var.pron->word});
  }

  Model cf_model(Inst& p, int k, bool* tee) {
    const Model m = m_.get(-1, p.unit(k), -1);
    if (!m.tee) *tee = false;
    return m;
  }

  // HTK's CreateWIModels: the models between the first and the last
  // context-defining unit, made last to first, each linked to the next.
  std::vector<int> inner_models(Inst& p, int first, int last) {
    std::vector<int> chain;  // first to last
    for (int j = last - 1; j > first; --j) {
      const Model m = m_.get(m_.left_of(p.var.units, j, 0), p.unit(j), m_.right_of(p.var.units, j, 0));
      if (!m.tee) p.tee = false;
      const int n = hmm_node(m, p.li);
      if (!chain.empty()) link(n, chain.front(), p.fct);
      chain.insert(chain.begin(), n);
    }
    return chain;
  }

  // The context-free units after unit `last`, copied after node `from`;
  // returns the last node.
  int cf_tail(Inst& p, int from, int last, float like, bool* tee) {
    for (int n = last + 1; n < p.size(); ++n) {
      const int dest = hmm_node(cf_model(p, n, tee), p.li);
      link(from, dest, like);
      from = dest;
    }
    return from;
  }

  // The model of unit q for right context `rc` (and left context lc),
  // shared among the contexts that give the same physical model.
  const Made& end_model(Inst& p, std::vector<Made>& ends, const Model& m, int q, float like,
                        bool init_tee, bool* any_tee) {
    for (const Made& e : ends)
      if (e.hmm == m.hmm) return e;
    bool tee = m.tee ? init_tee : false;
    const int node = hmm_node(m, p.li);
    const int tail = cf_tail(p, node, q, like, &tee);
    if (tee) *any_tee = true;
    ends.push_back({node, tail, m.hmm});
    return ends.back();
  }

  // HTK's CreateXEModels: words with two or more context-defining units.
  void word_ends(Inst& p, int first, int last, const std::vector<int>& chain) {
    std::vector<Made> ends, starts;
    bool any_tee = false;
    const int lq = m_.left_of(p.var.units, last, -1);
    for (int j = 0; j < xc_; ++j) {
      if (p.rc[j] == kNone) continue;
      const Made& e = end_model(p, ends, m_.get(lq, p.unit(last), j), last, p.fct, true, &any_tee);
      link(e.tail, p.rc[j], p.fct);
      if (p.fci) break;
    }
    if (!any_tee) p.tee = false;
    if (!chain.empty())
      for (auto e = ends.rbegin(); e != ends.rend(); ++e) link(chain.back(), e->node, p.fct);
    any_tee = false;
    const int rp = m_.right_of(p.var.units, first, -1);
    for (int j = 0; j < xc_; ++j) {
      if (p.lc[j] == kNone) continue;
      const Model m = m_.get(j, p.unit(first), rp);
      const Made* s = nullptr;
      for (const Made& x : starts)
        if (x.hmm == m.hmm) s = &x;
      if (!s) {
        bool tee = m.tee;
        const int node = hmm_node(m, p.li);
        if (!chain.empty())
          link(node, chain.front(), p.fct);
        else
          for (auto e = ends.rbegin(); e != ends.rend(); ++e) link(node, e->node, p.fct);
        int head = node;
        for (int n = first - 1; n >= 0; --n) {
          const int prev = hmm_node(cf_model(p, n, &tee), p.li);
          link(prev, head, p.fct);
          head = prev;
        }
        if (tee) any_tee = true;
        starts.push_back({node, head, m.hmm});
        s = &starts.back();
      }
      p.lc[j] = s->tail;  // the start of the context-free models before it
    }
    if (!any_tee) p.tee = false;
  }

  // HTK's CreateX1Model: words with one context-defining unit.
  void one_phone_word(Inst& p, int q) {
    if (m_.independent(p.unit(q)))
      independent_word(p, q);
    else if (!m_.has_left())
      right_context_word(p, q);
    else
      crossbar_word(p, q);
  }

  void independent_word(Inst& p, int q) {
    const int start = hmm_node(cf_model(p, q, &p.tee), p.li);
    const int tail = cf_tail(p, start, q, p.fct, &p.tee);
    std::vector<int> done;
    for (int j = 0; j < xc_; ++j) {
      const int w = p.rc[j];
      if (w == kNone || std::find(done.begin(), done.end(), w) != done.end()) continue;
      done.push_back(w);
      link(tail, w, p.fct);
    }
    int head = start;
    for (int n = q - 1; n >= 0; --n) {
      const int prev = hmm_node(cf_model(p, n, &p.tee), p.li);
      link(prev, head, p.fct);
      head = prev;
    }
    for (int j = 0; j < xc_; ++j)
      if (p.lc[j] != kNone) p.lc[j] = head;
  }

  // The context-free units before unit q (or, for q = 0, a collating
  // node): its first and last node. first_tee: where the first unit's
  // tee-ness counts (HTK does not count it for the crossbar).
  std::pair<int, int> start_chain(Inst& p, int q, float like, bool* first_tee, bool* tee) {
    if (q == 0) {
      const int n = null_node(p.li);
      return {n, n};
    }
    const int head =
        hmm_node(first_tee ? cf_model(p, 0, first_tee) : m_.get(-1, p.unit(0), -1), p.li);
    int node = head;
    for (int n = 1; n < q; ++n) {
      const int dest = hmm_node(cf_model(p, n, tee), p.li);
      link(node, dest, like);
      node = dest;
    }
    return {head, node};
  }

  // No left contexts in the list: one start, a model per right context.
  void right_context_word(Inst& p, int q) {
    const auto [head, linker] = start_chain(p, q, 0.0f, &p.tee, &p.tee);
    for (int j = 0; j < xc_; ++j)
      if (p.lc[j] != kNone) p.lc[j] = head;
    std::vector<Made> ends;
    bool any_tee = false;
    for (int k = 0; k < xc_; ++k) {
      if (p.rc[k] == kNone) continue;
      const Made& e = end_model(p, ends, m_.get(0, p.unit(q), k), q, 0.0f, true, &any_tee);
      link(e.tail, p.rc[k], 0.0f);
    }
    if (!any_tee) p.tee = false;
    for (auto e = ends.rbegin(); e != ends.rend(); ++e) link(linker, e->node, 0.0f);
  }

  // A model per (left, right) context pair, a start per left context.
  void crossbar_word(Inst& p, int q) {
    bool any_tee = false;
    for (int j = 0; j < xc_; ++j) {
      if (p.lc[j] == kNone) continue;
      bool init_tee = true;
      const auto [head, linker] = start_chain(p, q, p.fct, nullptr, &init_tee);
      p.lc[j] = head;
      std::vector<Made> ends;
      for (int k = 0; k < xc_; ++k) {
        if (p.rc[k] == kNone) continue;
        const Made& e = end_model(p, ends, m_.get(j, p.unit(q), k), q, p.fct, init_tee, &any_tee);
        link(e.tail, p.rc[k], p.fct);
      }
      for (auto e = ends.rbegin(); e != ends.rend(); ++e)
        link(linker, e->node, q == 0 ? 0.0f : p.fct);
    }
    if (!any_tee) p.tee = false;
  }

  // ---- the network's entry and exit (AddInitialFinal) ----
  void initial_final() {
    int ninitial = 0;
    for (size_t i = 0; i < lat_.nodes.size(); ++i)
      if (!has_pred_[i]) ninitial += static_cast<int>(by_node_[i].size());
    if (ninitial == 0) raise(8232, "AddInitialFinal: No initial links found");
    NetNode ends;
    ends.tr0 = true;
    net_.initial = new_node(ends);
    net_.final = new_node(ends);
    for (size_t i = 0; i < lat_.nodes.size(); ++i) {
      if (has_pred_[i]) continue;
      for (int id : by_node_[i])
        link(net_.initial,
             insts_[id].size() != 0 ? first_model(id, 0) : word_end(id, 0, 0, false), 0.0f);
    }
    for (size_t i = 0; i < lat_.nodes.size(); ++i) {
      if (has_succ_[i]) continue;
      for (int id : by_node_[i]) {
        const Inst& p = insts_[id];
        const int w = word_end(id, p.size() == 0 ? 0 : p.fc, 0, false);
        if (!pending_[w].empty()) raise(8232, "AddInitialFinal: End node already connected");
        link(w, net_.final, 0.0f);
      }
    }
  }

  const Lattice& lat_;
  const Dictionary& dict_;
  const ModelContexts& m_;
  NetworkOptions opt_;
  const int xc_;
  LmShares lm_;
  Network net_;
  std::vector<std::vector<NetLink>> pending_;
  std::vector<Inst> insts_;
  std::vector<std::vector<int>> by_node_;  // instance ids of each lattice node, HTK's order
  std::vector<char> has_pred_, has_succ_;
  std::vector<std::vector<int>> preds_, succs_;
  std::map<std::tuple<int, int, int>, int> words_;
};

}  // namespace

Network expand_cross_word(const Lattice& lat, const Dictionary& dict, const ModelContexts& models,
                          const NetworkOptions& opt) {
  return CrossBuilder(lat, dict, models, opt).build();
}

}  // namespace ghtk
