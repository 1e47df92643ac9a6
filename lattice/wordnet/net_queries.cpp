#include "lattice/wordnet/net_queries.h"

#include <algorithm>
#include <map>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// Appends sub (and, recursively, its own sub-lattices) to out; returns the
// index of its start and end nodes in out.
std::pair<int, int> splice(const Lattice& top, const Lattice& sub, Lattice& out, int depth) {
  if (depth > 32) raise(8253, "ExpandLattice: sub-lattice nesting too deep (recursive?)");
  // As HTK: this level's own nodes first, then each sub-lattice's copy.
  std::vector<std::pair<int, int>> span(sub.nodes.size());
  for (size_t i = 0; i < sub.nodes.size(); ++i) {
    if (sub.nodes[i].sublat) continue;
    out.nodes.push_back(sub.nodes[i]);
    int k = static_cast<int>(out.nodes.size()) - 1;
    span[i] = {k, k};
  }
  for (size_t i = 0; i < sub.nodes.size(); ++i) {
    const SlfNode& n = sub.nodes[i];
    if (!n.sublat) continue;
    const Lattice* s = top.find_sublattice(*n.sublat);
    if (!s) raise(8253, "ExpandLattice: SUBLAT " + *n.sublat + " not found");
    span[i] = splice(top, *s, out, depth + 1);
  }
  for (const SlfLink& l : sub.links) {
    SlfLink c = l;
    c.start = span[l.start].second;
    c.end = span[l.end].first;
    out.links.push_back(c);
  }
  int st = sub.start_node(), en = sub.end_node();
  if (st < 0 || en < 0) raise(8253, "ExpandLattice: sub-lattice without start or end node");
  return {span[st].first, span[en].second};
}

}  // namespace

Lattice expand_sublattices(const Lattice& lat) {
  bool any = std::any_of(lat.nodes.begin(), lat.nodes.end(),
                         [](const SlfNode& n) { return n.sublat.has_value(); });
  if (!any) {
    Lattice out = lat;
    out.sublattices.clear();
    return out;
  }
  Lattice out = lat;
  out.nodes.clear();
  out.links.clear();
  out.sublattices.clear();
  splice(lat, lat, out, 1);
  return out;
}

std::set<WordSeq> word_sequences(const Lattice& in, size_t max_len) {
  Lattice lat = expand_sublattices(in);
  std::set<WordSeq> out;
  int start = lat.start_node(), end = lat.end_node();
  if (start < 0 || end < 0) return out;
  std::vector<std::vector<int>> succ(lat.nodes.size());
  for (const auto& l : lat.links) succ[l.start].push_back(l.end);
  std::set<std::pair<int, WordSeq>> seen;
  std::vector<std::pair<int, WordSeq>> stack;
  auto visit = [&](int node, WordSeq seq) {
    if (!lat.nodes[node].is_null()) {
      if (seq.size() >= max_len) return;
      seq.push_back(lat.nodes[node].word);
    }
    if (seen.emplace(node, seq).second) stack.emplace_back(node, std::move(seq));
  };
  visit(start, {});
  while (!stack.empty()) {
    auto [node, seq] = std::move(stack.back());
    stack.pop_back();
    if (node == end) out.insert(seq);
    for (int e : succ[node]) visit(e, seq);
  }
  return out;
}

bool accepts(const Lattice& in, const WordSeq& words) {
  Lattice lat = expand_sublattices(in);
  int start = lat.start_node(), end = lat.end_node();
  if (start < 0 || end < 0) return false;
  std::vector<std::vector<int>> succ(lat.nodes.size());
  for (const auto& l : lat.links) succ[l.start].push_back(l.end);
  // States: (node, words consumed including the node's own word).
  std::set<std::pair<int, size_t>> seen;
  std::vector<std::pair<int, size_t>> stack;
  auto visit = [&](int node, size_t pos) {
    if (!lat.nodes[node].is_null()) {
      if (pos >= words.size() || lat.nodes[node].word != words[pos]) return;
      ++pos;
    }
    if (seen.emplace(node, pos).second) stack.emplace_back(node, pos);
  };
  visit(start, 0);
  while (!stack.empty()) {
    auto [node, pos] = stack.back();
    stack.pop_back();
    if (node == end && pos == words.size()) return true;
    for (int e : succ[node]) visit(e, pos);
  }
  return false;
}

std::vector<std::string> network_words(const Lattice& in) {
  std::set<std::string> w;
  for (const auto& n : in.nodes)
    if (!n.sublat && n.word != "!NULL") w.insert(n.word);
  for (const auto& s : in.sublattices)
    for (const auto& n : s.nodes)
      if (!n.sublat && n.word != "!NULL") w.insert(n.word);
  return {w.begin(), w.end()};
}

}  // namespace ghtk
