#include "lattice/network/network.h"

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// One pronunciation instance of a lattice node (HTK's PronHolder).
struct PronInst {
  const Pronunciation* pron = nullptr;  // nullptr: !NULL node
  int start = -1;                       // first node of the chain (or the word node)
  int word = -1;                        // word-end node
};

class Builder {
 public:
  Builder(const Lattice& lat, const Dictionary& dict, const ModelLookup& models,
          const NetworkOptions& opt)
      : lat_(lat), dict_(dict), models_(models), opt_(opt) {}

  Network build() {
    check_words();
    factor_lm();
    const int nn = static_cast<int>(lat_.nodes.size());
    insts_.resize(nn);
    for (int i = 0; i < nn; ++i) make_instances(i);
    pending_.resize(net_.nodes.size());
    connect_arcs();
    connect_initial_final();
    flatten();
    mark_wd0();
    return std::move(net_);
  }

 private:
  // HTK rejects a lattice word missing from the dictionary while reading it.
  void check_words() {
    for (const auto& n : lat_.nodes) {
      if (n.sublat) raise(8220, "InitPronHolders: Expand lattice before making network");
      if (n.word == "!NULL") continue;
      if (!dict_.find(n.word)) raise(8251, "ReadLattice: Word " + n.word + " not in dict");
    }
  }

  // HTK's InitPronHolders with FACTORLM: each node's best incoming LM
  // score (single precision, as HTK's arcs hold it) is taken off its
  // incoming arcs; the node's pronunciations get it back spread over
  // their models' links.
  void factor_lm() {
    arc_lm_.resize(lat_.links.size());
    for (size_t a = 0; a < lat_.links.size(); ++a) arc_lm_[a] = static_cast<float>(lat_.links[a].lm);
    node_lm_.assign(lat_.nodes.size(), 0.0f);
    if (!opt_.factor_lm) return;
    std::vector<char> has_pred(lat_.nodes.size(), 0);
    for (size_t a = 0; a < lat_.links.size(); ++a) {
      const int e = lat_.links[a].end;
      if (!has_pred[e] || arc_lm_[a] > node_lm_[e]) node_lm_[e] = arc_lm_[a];
      has_pred[e] = 1;
    }
    for (size_t a = 0; a < lat_.links.size(); ++a)
      arc_lm_[a] = static_cast<float>(static_cast<double>(arc_lm_[a]) - node_lm_[lat_.links[a].end]);
  }

  int new_node(NetNode n) {
    net_.nodes.push_back(std::move(n));
    return static_cast<int>(net_.nodes.size()) - 1;
  }

  // One pronunciation as the network uses it: its units, with the
  // ADDSILPHONES changes.
  struct Variant {
    const Pronunciation* pron;
    std::vector<std::string> units;
  };

  // The pronunciation instances of a word as HTK's InitPronHolders makes
  // them: with ADDSILPHONES a trailing silence unit ("-x" or "x") is
  // stripped and one instance made per added unit ("+x" or "x"; "+" alone
  // adds nothing); duplicates (same units and probability as an earlier
  // one) are dropped unless REMDUPPRON is off; the list is in reverse
  // order because HTK prepends each instance to it.
  std::vector<Variant> variants_of(const std::vector<Pronunciation>& all) {
    std::vector<Variant> made;
    for (const auto& p : all) {
      size_t n = p.units.size();
      if (n > 0)
        for (const auto& s : opt_.strip_units)
          if (p.units.back() == s) {
            --n;
            break;
          }
      if (p.units.empty() || opt_.add_units.empty() || n == 0) {
        if (n == 0) n = p.units.size();
        made.push_back({&p, {p.units.begin(), p.units.begin() + n}});
        continue;
      }
      for (const auto& add : opt_.add_units) {
        Variant v{&p, {p.units.begin(), p.units.begin() + n}};
        if (!add.empty()) v.units.push_back(add);
        made.push_back(std::move(v));
      }
    }
    std::vector<Variant> kept;
    for (auto& v : made) {
      const bool dup = opt_.remove_duplicate_prons &&
                       std::any_of(kept.begin(), kept.end(), [&](const Variant& k) {
                         return k.units == v.units && k.pron->prob == v.pron->prob;
                       });
      if (dup)
        ++net_.duplicate_prons;
      else
        kept.push_back(std::move(v));
    }
    return {kept.rbegin(), kept.rend()};
  }

  void make_instances(int li) {
    const SlfNode& ln = lat_.nodes[li];
    const std::vector<Pronunciation>* prons = dict_.find(ln.word);
    bool null_word = ln.word == "!NULL";
    if (null_word && prons) {
      // A !NULL entry with units is a real word; an empty one stays null.
      bool has_units = false;
      for (const auto& p : *prons) has_units = has_units || !p.units.empty();
      if (!has_units) prons = nullptr;
    }
    if (!prons) {
      NetNode w;
      w.kind = NetNode::Word;
      w.tr0 = true;
      w.tag = ln.tag.value_or("");
      w.lattice_node = li;
      int id = new_node(w);
      insts_[li].push_back({nullptr, id, id});
      return;
    }
    for (const Variant& var : variants_of(*prons)) {
      const Pronunciation* p = var.pron;
      NetNode w;
      w.kind = NetNode::Word;
      w.tr0 = true;
      w.pron = p;
      w.pron_num = static_cast<int>(p - prons->data()) + 1;
      w.tag = ln.tag.value_or("");
      w.lattice_node = li;
      // Model nodes first (in unit order), then the word end.
      std::vector<int> chain;
      bool all_tee = !var.units.empty();
      for (const auto& unit : var.units) {
        NetNode h;
        h.kind = NetNode::Hmm;
        bool tee = false;
        if (!models_(unit, &h.hmm, &tee))
          raise(8231, "GetHCIModel: Cannot find hmm [\?\?\?-]" + unit + "[+\?\?\?]");
        h.tr0 = tee;
        all_tee = all_tee && tee;
        h.lattice_node = li;
        chain.push_back(new_node(h));
      }
      if (all_tee) net_.tee_words.push_back({w.pron_num, p->word});
      int word = new_node(w);
      const float fct = chain.empty() ? 0.0f
                                      : static_cast<float>(static_cast<double>(node_lm_[li]) /
                                                           static_cast<int>(chain.size()));
      for (size_t k = 0; k + 1 < chain.size(); ++k) link_later(chain[k], chain[k + 1], fct);
      if (!chain.empty()) link_later(chain.back(), word, fct);
      insts_[li].push_back({p, chain.empty() ? word : chain.front(), word});
    }
  }

  void link_later(int from, int to, float like) {
    if (static_cast<size_t>(from) >= pending_.size()) pending_.resize(net_.nodes.size());
    pending_[from].push_back({to, like});
  }

  void connect_arcs() {
    for (size_t a = 0; a < lat_.links.size(); ++a)
      for (const auto& l : insts_[lat_.links[a].start])
        for (const auto& r : insts_[lat_.links[a].end]) link_later(l.word, r.start, arc_lm_[a]);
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

  // Copies the links into one array. Within a node, links to nodes a token
  // crosses in the same frame are moved to the front with HTK's pairwise
  // swaps (the resulting order is not a stable partition).
  void flatten() {
    pending_.resize(net_.nodes.size());
    for (size_t n = 0; n < net_.nodes.size(); ++n) {
      auto& ls = pending_[n];
      for (size_t i = 0; i < ls.size(); ++i) {
        if (net_.nodes[ls[i].node].tr0) continue;
        size_t j = i + 1;
        while (j < ls.size() && !net_.nodes[ls[j].node].tr0) ++j;
        if (j >= ls.size()) break;
        std::swap(ls[i], ls[j]);
      }
      net_.nodes[n].first_link = static_cast<int>(net_.links.size());
      net_.nodes[n].num_links = static_cast<int>(ls.size());
      net_.links.insert(net_.links.end(), ls.begin(), ls.end());
    }
  }

  bool reaches_word(int node, int depth) const {
    const NetNode& n = net_.nodes[node];
    if (n.kind == NetNode::Word) return true;
    if (!n.tr0 || depth > 1000) return false;
    for (int i = 0; i < n.num_links; ++i)
      if (reaches_word(net_.links[n.first_link + i].node, depth + 1)) return true;
    return false;
  }

  void mark_wd0() {
    for (auto& n : net_.nodes) {
      if (n.kind != NetNode::Hmm) continue;
      for (int i = 0; i < n.num_links && !n.wd0; ++i)
        if (reaches_word(net_.links[n.first_link + i].node, 0)) n.wd0 = true;
    }
  }

  const Lattice& lat_;
  const Dictionary& dict_;
  const ModelLookup& models_;
  NetworkOptions opt_;
  std::vector<float> arc_lm_;   // LM score of each lattice arc on the word links
  std::vector<float> node_lm_;  // LM score factored into each lattice node's words
  Network net_;
  std::vector<std::vector<PronInst>> insts_;
  std::vector<std::vector<NetLink>> pending_;
};

}  // namespace

NetworkOptions NetworkOptions::from_config(const Config& cfg) {
  NetworkOptions o;
  o.remove_duplicate_prons = cfg.bool_or("HNET", "REMDUPPRON", true);
  o.factor_lm = cfg.bool_or("HNET", "FACTORLM", false);
  for (const char* name : {"FORCECXTEXP", "ALLOWXWRDEXP"})
    if (cfg.bool_or("HNET", name, false))
      raise(8230, strf("ExpandWordNet: HNET: %s = T is not supported (context-free networks, "
                       "LM scores on word links only)", name));
  if (auto s = cfg.get_string("HNET", "ADDSILPHONES"))
    for (const std::string& w : split_ws(*s)) {
      const char sign = w[0] == '+' || w[0] == '-' ? w[0] : 0;
      const std::string unit = sign ? w.substr(1) : w;
      if (sign != '-') o.add_units.push_back(unit);
      if (sign != '+' && !unit.empty()) o.strip_units.push_back(unit);
    }
  return o;
}

Network expand_network(const Lattice& lat, const Dictionary& dict, const ModelLookup& models,
                       const NetworkOptions& opt) {
  return Builder(lat, dict, models, opt).build();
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
