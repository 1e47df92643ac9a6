#include "lattice/network/network.h"

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "lattice/network/cross_word_network.h"
#include "lattice/network/expansion_parts.h"
#include "lattice/network/model_contexts.h"

namespace ghtk {

namespace {

// One pronunciation instance of a lattice node (HTK's PronHolder).
struct PronInst {
  const Pronunciation* pron = nullptr;  // nullptr: !NULL node
  int start = -1;                       // first node of the chain (or the word node)
  int word = -1;                        // word-end node
};

// Context free and word-internal networks: a chain of models per
// pronunciation, the models chosen from the contexts within the word.
class Builder {
 public:
  Builder(const Lattice& lat, const Dictionary& dict, const ModelContexts& models,
          const NetworkOptions& opt)
      : lat_(lat), dict_(dict), models_(models), opt_(opt) {}

  Network build() {
    lm_ = share_lm(lat_, opt_);
    const int nn = static_cast<int>(lat_.nodes.size());
    insts_.resize(nn);
    for (int i = 0; i < nn; ++i) make_instances(i);
    pending_.resize(net_.nodes.size());
    connect_arcs();
    connect_initial_final();
    finish_links(net_, pending_);
    return std::move(net_);
  }

 private:
  int new_node(NetNode n) {
    net_.nodes.push_back(std::move(n));
    return static_cast<int>(net_.nodes.size()) - 1;
  }

  // The models of a pronunciation, looked up in HTK's order (the inner
  // units last to first, then the last, then the first) so that a missing
  // one is reported as HTK reports it.
  std::vector<ModelContexts::Model> models_of(const std::vector<std::string>& u) const {
    const int n = static_cast<int>(u.size());
    std::vector<ModelContexts::Model> m(n);
    auto at = [&](int k) {
      m[k] = models_.get(k == 0 ? 0 : models_.left_of(u, k, 0), u[k],
                         k == n - 1 ? 0 : models_.right_of(u, k, 0));
    };
    for (int k = n - 2; k > 0; --k) at(k);
    if (n > 1) at(n - 1);
    if (n > 0) at(0);
    return m;
  }

  void make_instances(int li) {
    const SlfNode& ln = lat_.nodes[li];
    for (const PronVariant& var : node_variants(ln, dict_, opt_, &net_.duplicate_prons)) {
      NetNode w;
      w.kind = NetNode::Word;
      w.tr0 = true;
      w.pron = var.pron;
      w.pron_num = var.pron_num;
      w.tag = ln.tag.value_or("");
      w.lattice_node = li;
      if (!var.pron) {
        const int id = new_node(w);
        insts_[li].push_back({nullptr, id, id});
        continue;
      }
      // Model nodes first (in unit order), then the word end.
      std::vector<int> chain;
      bool all_tee = !var.units.empty();
      for (const ModelContexts::Model& m : models_of(var.units)) {
        NetNode h;
        h.kind = NetNode::Hmm;
        h.hmm = m.hmm;
        h.tr0 = m.tee;
        all_tee = all_tee && m.tee;
        h.lattice_node = li;
        chain.push_back(new_node(h));
      }
      if (all_tee) net_.tee_words.push_back({w.pron_num, var.pron->word});
      const int word = new_node(w);
      const float fct = chain.empty() ? 0.0f
                                      : static_cast<float>(static_cast<double>(lm_.node[li]) /
                                                           static_cast<int>(chain.size()));
      for (size_t k = 0; k + 1 < chain.size(); ++k) link_later(chain[k], chain[k + 1], fct);
      if (!chain.empty()) link_later(chain.back(), word, fct);
      insts_[li].push_back({var.pron, chain.empty() ? word : chain.front(), word});
    }
  }

  void link_later(int from, int to, float like) {
    if (static_cast<size_t>(from) >= pending_.size()) pending_.resize(net_.nodes.size());
    pending_[from].push_back({to, like});
  }

  void connect_arcs() {
    for (size_t a = 0; a < lat_.links.size(); ++a)
      for (const auto& l : insts_[lat_.links[a].start])
        for (const auto& r : insts_[lat_.links[a].end]) link_later(l.word, r.start, lm_.arc[a]);
  }

  void connect_initial_final() {
    const int nn = static_cast<int>(lat_.nodes.size());
    std::vector<bool> has_pred(nn, false), has_succ(nn, false);
    for (const auto& l : lat_.links) has_pred[l.end] = has_succ[l.start] = true;
    NetNode init;
    init.kind = NetNode::Word;
    init.tr0 = true;
    net_.initial = new_node(init);
    NetNode fin = init;
    net_.final = new_node(fin);
    pending_.resize(net_.nodes.size());
    int ninitial = 0;
    for (int i = 0; i < nn; ++i) {
      if (has_pred[i]) continue;
      for (const auto& p : insts_[i]) link_later(net_.initial, p.start, 0.0f), ++ninitial;
    }
    if (ninitial == 0) raise(8232, "AddInitialFinal: No initial links found");
    for (int i = 0; i < nn; ++i) {
      if (has_succ[i]) continue;
      for (const auto& p : insts_[i]) {
        if (!pending_[p.word].empty()) raise(8232, "AddInitialFinal: End node already connected");
        link_later(p.word, net_.final, 0.0f);
      }
    }
  }

  const Lattice& lat_;
  const Dictionary& dict_;
  const ModelContexts& models_;
  NetworkOptions opt_;
  LmShares lm_;
  Network net_;
  std::vector<std::vector<PronInst>> insts_;
  std::vector<std::vector<NetLink>> pending_;
};

// HTK's choice in ExpandWordNet: context free when the dictionary's units
// are all models (and nothing forces expansion), else the list's contexts;
// cross word when allowed and forced or the word-internal names do not
// cover the dictionary.
ModelContexts choose_contexts(const Dictionary& dict, const ModelCatalog& models,
                              const NetworkOptions& o) {
  ModelContexts free(models.lookup, o);
  const bool forced = o.force_cxt_exp || o.force_left_bi || o.force_right_bi;
  if (models.logical.empty() || !(o.allow_xwrd_exp || o.allow_cxt_exp) ||
      (!forced && free.closed(dict))) {
    if (o.force_cxt_exp && !(o.allow_xwrd_exp || o.allow_cxt_exp))
      raise(8230, "ExpandWordNet: No contexts defined and FORCECXTEXT is true");
    return free;
  }
  ModelContexts cx(models.lookup, o, models.logical, models.label_order);
  const int nc = cx.num_contexts();
  if (o.allow_xwrd_exp && nc > 0 && (forced || !cx.internal(dict))) cx.set_cross(nc + 1);
  return cx;
}

}  // namespace

NetworkOptions NetworkOptions::from_config(const Config& cfg) {
  NetworkOptions o;
  o.remove_duplicate_prons = cfg.bool_or("HNET", "REMDUPPRON", true);
  o.factor_lm = cfg.bool_or("HNET", "FACTORLM", false);
  o.force_cxt_exp = cfg.bool_or("HNET", "FORCECXTEXP", false);
  o.allow_cxt_exp = cfg.bool_or("HNET", "ALLOWCXTEXP", true);
  o.allow_xwrd_exp = cfg.bool_or("HNET", "ALLOWXWRDEXP", false);
  o.force_left_bi = cfg.bool_or("HNET", "FORCELEFTBI", false);
  o.force_right_bi = cfg.bool_or("HNET", "FORCERIGHTBI", false);
  o.cf_word_boundary = cfg.bool_or("HNET", "CFWORDBOUNDARY", true);
  if (auto s = cfg.get_string("HNET", "ADDSILPHONES"))
    for (const std::string& w : split_ws(*s)) {
      const char sign = w[0] == '+' || w[0] == '-' ? w[0] : 0;
      const std::string unit = sign ? w.substr(1) : w;
      if (sign != '-') o.add_units.push_back(unit);
      if (sign != '+' && !unit.empty()) o.strip_units.push_back(unit);
    }
  return o;
}

Network expand_network(const Lattice& lat, const Dictionary& dict, const ModelCatalog& models,
                       const NetworkOptions& opt) {
  check_lattice_words(lat, dict);
  const ModelContexts cx = choose_contexts(dict, models, opt);
  if (cx.cross() > 0) return expand_cross_word(lat, dict, cx, opt);
  return Builder(lat, dict, cx, opt).build();
}

Network expand_network(const Lattice& lat, const Dictionary& dict, const ModelLookup& models,
                       const NetworkOptions& opt) {
  return expand_network(lat, dict, ModelCatalog{models, {}, {}}, opt);
}

Lattice lattice_from_words(const std::vector<std::string>& words, const std::string& boundary,
                           const Dictionary& dict) {
  std::vector<std::string> seq;
  if (!boundary.empty()) seq.push_back(boundary);
  seq.insert(seq.end(), words.begin(), words.end());
  if (!boundary.empty()) seq.push_back(boundary);
  Lattice lat;
  for (size_t i = 0; i < seq.size(); ++i) {
    if (!dict.find(seq[i]))
      raise(8220, "LatticeFromLabels: Word " + seq[i] + " not defined in dictionary");
    SlfNode n;
    n.word = seq[i];
    lat.nodes.push_back(n);
    if (i > 0) {
      SlfLink l;
      l.start = static_cast<int>(i) - 1;
      l.end = static_cast<int>(i);
      lat.links.push_back(l);
    }
  }
  return lat;
}

}  // namespace ghtk
