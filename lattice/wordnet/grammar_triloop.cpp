// << L-X+R | ... >>: HParse's context-dependent loop. Each element
// L1-X1+R1 is followed by every element L2-X2+R2 with X1 matching L2 and
// X2 matching R1 (a context matches a name, or any member of a variable
// defined as a list of alternatives; a missing context matches anything).
// TLOOP_BEGIN+R and TLOOP_END-L (added when absent) are the loop's entry
// and exit.
#include <algorithm>
#include <string>
#include <vector>

#include "htkio/base/error.h"
#include "lattice/wordnet/grammar_net.h"

namespace ghtk::hparse {

// The elements of the loop being built: each one's split name, the outer
// glue nodes a (before) and b (after), and the join matrix (jm[i][j]: an
// arc from element i to element j).
struct Builder::TriLoop {
  Node* a = nullptr;
  Node* b = nullptr;
  std::vector<TriName> tri;
  std::vector<std::vector<char>> jm;
  int n() const { return static_cast<int>(tri.size()); }
  std::vector<Node*>& elements() const { return a->succ->links; }
};

void Builder::make_triloop(Node*& hd, Node*& tl) {
  TriLoop loop;
  loop.a = skip_loop_glue(hd, true);
  loop.b = skip_loop_glue(tl, false);
  if (loop.a->succ->links.size() != loop.b->pred->links.size())
    raise(3131, "MakeTriLoop: Incorrectly formed tri-loop detected");
  for (Node* x : loop.a->succ->links) loop.tri.push_back(split_tri_name(name(x->name)));
  add_tloop_ends(loop);
  substitute_variables(loop);
  const int n = loop.n(), last = n - 1, first = n - 2;
  loop.jm.assign(n, std::vector<char>(n, 0));
  fill_join_matrix(loop, true);
  make_loop_links(loop, true);
  for (auto& row : loop.jm) std::fill(row.begin(), row.end(), 0);
  fill_join_matrix(loop, false);
  make_loop_links(loop, false);

  std::vector<Node*>& el = loop.elements();
  hd = el[first];
  tl = el[last];
  hd->name = kNoName;
  tl->name = kNoName;
  for (Node* g : {loop.a, loop.b}) {
    free_set(g->succ);
    g->succ = nullptr;
    free_set(g->pred);
    g->pred = nullptr;
  }
}

// HTK's FindLoopBegin / FindLoopEnd: the glue around the list of
// alternatives is dropped; returns the node whose successors (begin) or
// predecessors (end) are the elements.
Node* Builder::skip_loop_glue(Node* p, bool begin) {
  for (;;) {
    LinkSet*& inner = begin ? p->succ : p->pred;
    // Glue that ends before any element (an optional or empty body, which
    // HTK follows into a null pointer): not a list of alternatives.
    if (!inner || inner->links.empty())
      raise(3131, "MakeTriLoop: Incorrectly formed tri-loop detected");
    if (inner->links[0]->name != kNoName) return p;
    LinkSet*& outer = begin ? p->pred : p->succ;
    free_set(outer);
    outer = nullptr;
    LinkSet* s = inner;
    inner = nullptr;
    p = s->links[0];
    free_set(s);
  }
}

// HTK's SplitTriName: "L-X+R" into its ids (-1 for a missing context).
Builder::TriName Builder::split_tri_name(std::string s) {
  TriName sp;
  size_t plus = s.rfind('+');
  if (plus != std::string::npos) {
    sp.r = intern(s.substr(plus + 1));
    s.resize(plus);
  }
  size_t minus = s.find('-');
  if (minus != std::string::npos) {
    sp.l = intern(s.substr(0, minus));
    sp.m = intern(s.substr(minus + 1));
  } else {
    sp.m = intern(s);
  }
  return sp;
}

// HTK's AddTLoopBeginEnd: TLOOP_BEGIN and TLOOP_END (added when absent)
// become the last two elements, with empty outer contexts.
void Builder::add_tloop_ends(TriLoop& loop) {
  int n = loop.n();
  int ib = -1, ie = -1;
  for (int i = 0; i < n && ib < 0; ++i)
    if (loop.tri[i].m == kTloopBegin) ib = i;
  for (int i = 0; i < n && ie < 0; ++i)
    if (loop.tri[i].m == kTloopEnd) ie = i;
  auto add_end = [&](int id) {
    Node* p = create(id, &chain, kChunk, kChunk);
    head_merge(loop.a, p);
    tail_merge(p, loop.b);
    TriName sp;
    sp.m = id;
    loop.tri.push_back(sp);
    return loop.n() - 1;
  };
  if (ib < 0) ib = add_end(kTloopBegin);
  if (ie < 0) ie = add_end(kTloopEnd);
  n = loop.n();
  std::vector<Node*>& el = loop.elements();
  auto swap_names = [](Node* x, Node* y) {
    std::swap(x->name, y->name);
    std::swap(x->ext, y->ext);
  };
  if (ie != n - 1) {
    std::swap(loop.tri[n - 1], loop.tri[ie]);
    swap_names(el[ie], el[n - 1]);
    if (ib == n - 1) ib = ie;
  }
  if (ib != n - 2) {
    std::swap(loop.tri[n - 2], loop.tri[ib]);
    swap_names(el[ib], el[n - 2]);
  }
  const int empty = intern("");
  loop.tri[n - 2].l = empty;
  loop.tri[n - 1].r = empty;
}

// HTK's MakeTriSubNets: elements named like a variable are replaced by a
// copy of its network.
void Builder::substitute_variables(TriLoop& loop) {
  std::vector<Node*>& el = loop.elements();
  for (int i = 0; i < loop.n(); ++i) {
    auto it = defs_.find(loop.tri[i].m);
    el[i]->subnet = nullptr;
    if (it == defs_.end()) continue;
    nets_.push_back(clone(*it->second));
    Net* sub = &nets_.back();
    el[i]->subnet = sub;
    Node* p = sub->chain;
    while (p->chain) p = p->chain;
    p->chain = chain;
    chain = sub->chain;
    el[i]->name = kNoName;
  }
}

// HTK's DoesMatch: a context matches a name, or any member of a variable
// defined as a list of alternatives; a missing context matches anything.
bool Builder::context_matches(int s, int ctx) const {
  if (ctx < 0) return true;
  auto it = defs_.find(ctx);
  if (it == defs_.end()) return s == ctx;
  for (Node* x : it->second->entry->succ->links)
    if (x->name == s) return true;
  return false;
}

// HTK's FillSuccJM / FillPredJM: element j follows element i (succ) or
// precedes it (pred) when the contexts agree; the loop's entry reaches the
// elements whose left context its right one matches, and so on.
void Builder::fill_join_matrix(TriLoop& loop, bool succ) {
  const int n = loop.n(), last = n - 1, first = n - 2;
  const auto& tri = loop.tri;
  auto& jm = loop.jm;
  for (int i = 0; i < n - 2; ++i)
    for (int j = 0; j < n - 2; ++j) {
      const bool join = succ ? context_matches(tri[j].m, tri[i].r) && context_matches(tri[i].m, tri[j].l)
                             : context_matches(tri[i].m, tri[j].r) && context_matches(tri[j].m, tri[i].l);
      if (join) jm[i][j] = 1;
    }
  for (int j = 0; j < n - 2; ++j)
    if (succ ? context_matches(tri[j].m, tri[first].r) : context_matches(tri[j].m, tri[last].l))
      jm[succ ? first : last][j] = 1;
  for (int i = 0; i < n - 2; ++i)
    if (succ ? context_matches(tri[i].m, tri[last].l) : context_matches(tri[i].m, tri[first].r))
      jm[i][succ ? last : first] = 1;
}

// Rebuilds each element's successor (or predecessor) set from its row of
// the join matrix, sharing the set of an earlier element with the same row.
void Builder::make_loop_links(TriLoop& loop, bool succ) {
  const int n = loop.n();
  const int skip = succ ? n - 1 : n - 2;
  std::vector<Node*>& el = loop.elements();
  const auto& jm = loop.jm;
  for (int i = 0; i < n; ++i) {
    Node* self = el[i];
    if (i == skip) {
      (succ ? self->succ : self->pred)->links.clear();
      continue;
    }
    int same = -1;
    for (int j = 0; j < i && same < 0; ++j)
      if (jm[i] == jm[j]) same = j;
    LinkSet*& own = succ ? self->succ : self->pred;
    LinkSet* ls;
    if (same >= 0) {
      Node* p = el[same];
      ls = p->subnet ? (succ ? p->subnet->exit->succ : p->subnet->entry->pred)
                     : (succ ? p->succ : p->pred);
      ++ls->nuse;
    } else {
      int count = 0;
      for (char c : jm[i]) count += c;
      ls = new_set(count);
      for (int j = 0; j < n; ++j)
        if (jm[i][j]) {
          Node* t = el[j];
          ls->links.push_back(t->subnet ? (succ ? t->subnet->entry : t->subnet->exit) : t);
        }
    }
    free_set(own);
    own = nullptr;
    if (self->subnet) {
      LinkSet*& inner = succ ? self->subnet->exit->succ : self->subnet->entry->pred;
      free_set(inner);
      inner = ls;
    } else {
      own = ls;
    }
  }
}

}  // namespace ghtk::hparse
