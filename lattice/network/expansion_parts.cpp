#include "lattice/network/expansion_parts.h"

#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/dict/lattice_words.h"

namespace ghtk {

void check_lattice_words(const Lattice& lat, const Dictionary& dict) {
  require_words_in_dict(lat, dict);
  for (const auto& n : lat.nodes)
    if (n.sublat) raise(8220, "InitPronHolders: Expand lattice before making network");
}

namespace {

// With ADDSILPHONES a trailing silence unit ("-x" or "x") is stripped and
// one instance made per added unit ("+x" or "x"; "+" alone adds nothing).
void add_variants(const Pronunciation& p, int num, const NetworkOptions& opt,
                  std::vector<PronVariant>& made) {
  size_t n = p.units.size();
  if (n > 0)
    for (const auto& s : opt.strip_units)
      if (p.units.back() == s) {
        --n;
        break;
      }
  if (p.units.empty() || opt.add_units.empty() || n == 0) {
    if (n == 0) n = p.units.size();
    made.push_back({&p, num, {p.units.begin(), p.units.begin() + n}});
    return;
  }
  for (const auto& add : opt.add_units) {
    PronVariant v{&p, num, {p.units.begin(), p.units.begin() + n}};
    if (!add.empty()) v.units.push_back(add);
    made.push_back(std::move(v));
  }
}

}  // namespace

// Duplicates (same units and probability as an earlier one) are dropped
// unless REMDUPPRON is off; the list is in reverse order because HTK
// prepends each instance to it.
std::vector<PronVariant> node_variants(const SlfNode& ln, const Dictionary& dict,
                                       const NetworkOptions& opt, int* duplicates) {
  const std::vector<Pronunciation>* prons = dict.find(ln.word);
  if (ln.word == "!NULL" && prons) {
    // A !NULL entry with units is a real word; an empty one stays null.
    bool has_units = false;
    for (const auto& p : *prons) has_units = has_units || !p.units.empty();
    if (!has_units) prons = nullptr;
  }
  if (!prons) return {PronVariant{}};
  std::vector<PronVariant> made;
  for (size_t i = 0; i < prons->size(); ++i)
    add_variants((*prons)[i], static_cast<int>(i) + 1, opt, made);
  std::vector<PronVariant> kept;
  for (auto& v : made) {
    const bool dup = opt.remove_duplicate_prons &&
                     std::any_of(kept.begin(), kept.end(), [&](const PronVariant& k) {
                       return k.units == v.units && k.pron->prob == v.pron->prob;
                     });
    if (dup)
      ++*duplicates;
    else
      kept.push_back(std::move(v));
  }
  return {kept.rbegin(), kept.rend()};
}

// HTK's InitPronHolders with FACTORLM: each node's best incoming LM score
// is taken off its incoming arcs; the node's pronunciations get it back
// spread over their models' links.
LmShares share_lm(const Lattice& lat, const NetworkOptions& opt) {
  LmShares s;
  s.arc.resize(lat.links.size());
  for (size_t a = 0; a < lat.links.size(); ++a) s.arc[a] = static_cast<float>(lat.links[a].lm);
  s.node.assign(lat.nodes.size(), 0.0f);
  if (!opt.factor_lm) return s;
  std::vector<char> has_pred(lat.nodes.size(), 0);
  for (size_t a = 0; a < lat.links.size(); ++a) {
    const int e = lat.links[a].end;
    if (!has_pred[e] || s.arc[a] > s.node[e]) s.node[e] = s.arc[a];
    has_pred[e] = 1;
  }
  for (size_t a = 0; a < lat.links.size(); ++a)
    s.arc[a] = static_cast<float>(static_cast<double>(s.arc[a]) - s.node[lat.links[a].end]);
  return s;
}

namespace {

// Within a node, links to nodes a token crosses in the same frame are
// moved to the front with HTK's pairwise swaps (not a stable partition).
void tr0_first(const Network& net, std::vector<NetLink>& ls) {
  for (size_t i = 0; i < ls.size(); ++i) {
    if (net.nodes[ls[i].node].tr0) continue;
    size_t j = i + 1;
    while (j < ls.size() && !net.nodes[ls[j].node].tr0) ++j;
    if (j >= ls.size()) break;
    std::swap(ls[i], ls[j]);
  }
}

bool reaches_word(const Network& net, int node, int depth) {
  const NetNode& n = net.nodes[node];
  if (n.kind == NetNode::Word) return true;
  if (!n.tr0 || depth > 1000) return false;
  for (int i = 0; i < n.num_links; ++i)
    if (reaches_word(net, net.links[n.first_link + i].node, depth + 1)) return true;
  return false;
}

}  // namespace

void finish_links(Network& net, std::vector<std::vector<NetLink>>& pending) {
  pending.resize(net.nodes.size());
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    auto& ls = pending[n];
    tr0_first(net, ls);
    net.nodes[n].first_link = static_cast<int>(net.links.size());
    net.nodes[n].num_links = static_cast<int>(ls.size());
    net.links.insert(net.links.end(), ls.begin(), ls.end());
  }
  for (auto& n : net.nodes) {
    if (n.kind != NetNode::Hmm) continue;
    for (int i = 0; i < n.num_links && !n.wd0; ++i)
      if (reaches_word(net, net.links[n.first_link + i].node, 0)) n.wd0 = true;
  }
}

}  // namespace ghtk
