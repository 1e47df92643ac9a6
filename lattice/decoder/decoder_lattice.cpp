// The word lattice of a decoding (HTK's CreateLattice): one node per
// word-end record reachable from the final token set, one arc per record
// and per alternative (N-best; with one token the lattice is the best
// path). Nodes are numbered as HTK's MarkPaths does
// (depth first: a record, its history, then its alternatives' histories)
// and arcs made in HTK's LatFromPaths order, because both orders decide
// ties later on.
#include "lattice/decoder/decoder.h"

namespace ghtk {

void Decoder::build_lattice(const Tok& end, int end_n, const RelTok* end_set,
                            WordLattice& lat) const {
  // A word end's branches: its best token's history, then the alternatives.
  struct Branch {
    int prev;
    double like;
    float lm;
    int align;
  };
  auto branches_of = [&](int p, std::vector<Branch>& out) {
    out.clear();
    const PathRec& r = paths_[p];
    out.push_back({r.prev, r.like, r.lm, r.align});
    for (int x = r.alt; x >= 0; x = alts_[x].next)
      out.push_back({alts_[x].prev, alts_[x].like, alts_[x].lm, alts_[x].align});
  };
  std::vector<Branch> final_branches{{end.path, end.like, end.lm, end.align}};
  for (int k = 1; k < end_n; ++k)
    final_branches.push_back(
        {end_set[k].path, end.like + end_set[k].like, end_set[k].lm, end_set[k].align});

  // MarkPaths: node 0 is the start, 1 the end, then the records depth first.
  std::vector<int> num(paths_.size(), 0);
  int nn = 2;
  std::vector<int> stack;
  for (auto it = final_branches.rbegin(); it != final_branches.rend(); ++it)
    stack.push_back(it->prev);
  std::vector<Branch> br;
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    if (p < 0 || num[p]) continue;
    num[p] = nn++;
    branches_of(p, br);
    for (auto it = br.rbegin(); it != br.rend(); ++it) stack.push_back(it->prev);
  }

  lat = WordLattice();
  lat.lm_scale = scale_;
  lat.word_pen = wordpen_;
  lat.pr_scale = pscale_;
  lat.nodes.resize(nn);
  std::vector<char> filled(nn, 0);
  lat.nodes[0].has_word = false;
  filled[0] = 1;
  LatticeNode& fin = lat.nodes[1];
  fin.frame = frame_;
  fin.has_word = false;
  fin.variant = 0;
  fin.score = end.like;
  filled[1] = 1;
  auto fill = [&](int p) {
    const PathRec& r = paths_[p];
    const NetNode& nd = net_.nodes[r.node];
    LatticeNode& n = lat.nodes[num[p]];
    n.frame = r.frame;
    n.pron = nd.pron;
    n.variant = nd.pron ? nd.pron_num : 1;
    n.tag = nd.tag;
    n.score = r.like;
    filled[num[p]] = 1;
  };

  // LatFromPaths: each record's arcs, descending into a history the first
  // time it is reached.
  struct Visit {
    int node;       // lattice node of the record
    int frame;      // its frame
    const Pronunciation* pron;
    std::vector<Branch> branches;
    size_t next = 0;
  };
  std::vector<Visit> visits;
  visits.push_back({1, frame_, nullptr, final_branches});
  while (!visits.empty()) {
    Visit& v = visits.back();
    if (v.next == v.branches.size()) {
      visits.pop_back();
      continue;
    }
    const Branch b = v.branches[v.next++];
    const int end_node = v.node, end_frame = v.frame;
    const Pronunciation* pron = v.pron;
    LatticeArc a;
    a.start = b.prev >= 0 ? num[b.prev] : 0;
    a.end = end_node;
    const double prlk = b.prev >= 0 ? paths_[b.prev].like : 0.0;
    const float wp = is_real_word(pron) ? wordpen_ : 0.0f;
    float ac = static_cast<float>(b.like - prlk - b.lm * scale_ - wp);
    if (pron) {
      ac -= pron->log_prob() * pscale_;
      a.prlike = pron->log_prob();
    }
    a.aclike = ac;
    a.lmlike = b.lm;
    if (b.align >= 0) align_segments(end_frame, b.prev, b.align, b.like - b.lm * scale_ - wp, a.align);
    lat.arcs.push_back(std::move(a));
    if (b.prev >= 0 && !filled[num[b.prev]]) {
      fill(b.prev);
      Visit next{num[b.prev], paths_[b.prev].frame, net_.nodes[paths_[b.prev].node].pron, {}};
      branches_of(b.prev, next.branches);
      visits.push_back(std::move(next));
    }
  }
}

}  // namespace ghtk
