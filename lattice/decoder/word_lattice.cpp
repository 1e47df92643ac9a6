// Word lattice scores and paths. The N-best search is HTK's
// TranscriptionFromLattice: the best score from every node to the end by a
// backward pass in topological order, then an A* search from the start
// whose queue keeps equal scores newest first, and a sequence is kept only
// if its words differ from every sequence kept before.
#include "lattice/decoder/word_lattice.h"

#include <queue>

#include "htkio/base/error.h"
#include "htkio/base/log_math.h"

namespace ghtk {

double WordLattice::total_like(const LatticeArc& a) const {
  const float f = a.aclike * ac_scale + a.lmlike * lm_scale + a.prlike * pr_scale;
  return static_cast<double>(f) + (nodes[a.end].is_word() ? static_cast<double>(word_pen) : 0.0);
}

std::vector<std::vector<int>> best_paths(const WordLattice& lat, int n) {
  const int nn = static_cast<int>(lat.nodes.size());
  const int na = static_cast<int>(lat.arcs.size());
  // HTK links each new arc at the head of its nodes' lists.
  std::vector<std::vector<int>> foll(nn), pred(nn);
  for (int i = na - 1; i >= 0; --i) {
    foll[lat.arcs[i].start].push_back(i);
    pred[lat.arcs[i].end].push_back(i);
  }
  // Topological order: every node after its predecessors (HTK MarkBack).
  std::vector<int> rank(nn, -1), order;
  order.reserve(nn);
  for (int root = 0; root < nn; ++root) {
    if (rank[root] != -1) continue;
    std::vector<std::pair<int, size_t>> stack{{root, 0}};
    rank[root] = -2;
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next < pred[node].size()) {
        const int s = lat.arcs[pred[node][next++]].start;
        if (rank[s] == -1) {
          rank[s] = -2;
          stack.push_back({s, 0});
        }
        continue;
      }
      rank[node] = static_cast<int>(order.size());
      order.push_back(node);
      stack.pop_back();
    }
  }
  std::vector<double> to_end(nn);
  for (int i = 0; i < nn; ++i) to_end[i] = foll[i].empty() ? 0.0 : LZERO;
  for (int i = nn - 1; i > 0; --i) {
    const int node = order[i];
    for (int a : pred[node]) {
      const double s = to_end[node] + lat.total_like(lat.arcs[a]);
      double& best = to_end[lat.arcs[a].start];
      if (s > best) best = s;
    }
  }

  struct Entry {
    double score, like;
    int arc, prev;  // prev: the entry this one extends, -1 at the start
  };
  std::vector<Entry> entries;
  using Key = std::pair<double, int>;  // score, then the newest first
  std::priority_queue<Key> queue;
  auto push = [&](double like, int arc, int prev) {
    const double score = like + to_end[lat.arcs[arc].end];
    if (score < LSMALL) return;
    entries.push_back({score, like, arc, prev});
    queue.push({score, static_cast<int>(entries.size()) - 1});
  };
  for (int i = 0; i < nn; ++i) {
    if (!pred[i].empty()) continue;
    if (to_end[i] < LSMALL) raise(8522, "TranscriptionFromLattice: No route through lattice");
    for (int a : foll[i]) push(lat.total_like(lat.arcs[a]), a, -1);
  }
  auto same_word = [&](int x, int y) {
    const LatticeNode& a = lat.nodes[lat.arcs[entries[x].arc].end];
    const LatticeNode& b = lat.nodes[lat.arcs[entries[y].arc].end];
    if (a.has_word != b.has_word) return false;
    if (!a.has_word) return true;
    static const std::string null_word = "!NULL";
    return (a.pron ? a.pron->word : null_word) == (b.pron ? b.pron->word : null_word);
  };
  auto same_words = [&](int x, int y) {
    for (;;) {
      if (x == y) return true;
      if (x < 0 || y < 0 || !same_word(x, y)) return false;
      x = entries[x].prev;
      y = entries[y].prev;
    }
  };
  std::vector<int> answers;
  while (static_cast<int>(answers.size()) < n && !queue.empty()) {
    const int best = queue.top().second;
    queue.pop();
    const int node = lat.arcs[entries[best].arc].end;
    if (!foll[node].empty()) {
      for (int a : foll[node]) push(entries[best].like + lat.total_like(lat.arcs[a]), a, best);
      continue;
    }
    bool dup = false;
    for (int a : answers) dup = dup || same_words(best, a);
    if (!dup) answers.push_back(best);
  }
  std::vector<std::vector<int>> out;
  for (int a : answers) {
    std::vector<int> arcs;
    for (int e = a; e >= 0; e = entries[e].prev) arcs.push_back(entries[e].arc);
    out.emplace_back(arcs.rbegin(), arcs.rend());
  }
  return out;
}

std::vector<WordArc> path_arcs(const WordLattice& lat, const std::vector<int>& path) {
  std::vector<WordArc> out;
  for (int i : path) {
    const LatticeArc& a = lat.arcs[i];
    const LatticeNode& end = lat.nodes[a.end];
    WordArc w;
    w.pron = end.pron;
    w.is_final = !end.has_word;
    w.start_frame = lat.nodes[a.start].frame;
    w.end_frame = end.frame;
    w.aclike = a.aclike;
    w.lmlike = a.lmlike;
    w.prlike = a.prlike;
    w.align = a.align;
    out.push_back(std::move(w));
  }
  return out;
}

std::vector<int> first_arc_path(const WordLattice& lat) {
  std::vector<int> first(lat.nodes.size(), -1);
  for (int i = static_cast<int>(lat.arcs.size()) - 1; i >= 0; --i) first[lat.arcs[i].start] = i;
  std::vector<int> path;
  for (int a = first[0]; a >= 0; a = first[lat.arcs[a].end]) path.push_back(a);
  return path;
}

}  // namespace ghtk
