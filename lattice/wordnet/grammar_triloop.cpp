// << L-X+R | ... >>: HParse's context-dependent loop. Each element
// L1-X1+R1 is followed by every element L2-X2+R2 with X1 matching L2 and
// X2 matching R1 (a context matches a name, or any member of a variable
// defined as a list of alternatives; a missing context matches anything).
// TLOOP_BEGIN+R and TLOOP_END-L (added when absent) are the loop's entry
// and exit.
#include <vector>

#include "htkio/base/error.h"
#include "lattice/wordnet/grammar_net.h"

namespace ghtk::hparse {

namespace {

struct Split {
  int l = -1, m = -1, r = -1;  // -1: no context given
};

}  // namespace

void Builder::make_triloop(Node*& hd, Node*& tl) {
  // Skip the glue around the list of alternatives.
  Node* a = hd;
  while (a->succ->links[0]->name == kNoName) {
    free_set(a->pred);
    a->pred = nullptr;
    LinkSet* s = a->succ;
    a->succ = nullptr;
    a = s->links[0];
    free_set(s);
  }
  Node* b = tl;
  while (b->pred->links[0]->name == kNoName) {
    free_set(b->succ);
    b->succ = nullptr;
    LinkSet* s = b->pred;
    b->pred = nullptr;
    b = s->links[0];
    free_set(s);
  }
  if (a->succ->links.size() != b->pred->links.size())
    raise(3131, "MakeTriLoop: Incorrectly formed tri-loop detected");

  std::vector<Split> tri;
  for (Node* x : a->succ->links) {
    std::string s = name(x->name);
    Split sp;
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
    tri.push_back(sp);
  }

  // TLOOP_BEGIN and TLOOP_END become the last two elements.
  int n = static_cast<int>(tri.size());
  int ib = -1, ie = -1;
  for (int i = 0; i < n && ib < 0; ++i)
    if (tri[i].m == kTloopBegin) ib = i;
  for (int i = 0; i < n && ie < 0; ++i)
    if (tri[i].m == kTloopEnd) ie = i;
  auto add_end = [&](int id) {
    Node* p = create(id, &chain, kChunk, kChunk);
    head_merge(a, p);
    tail_merge(p, b);
    Split sp;
    sp.m = id;
    tri.push_back(sp);
    return static_cast<int>(tri.size()) - 1;
  };
  if (ib < 0) ib = add_end(kTloopBegin);
  if (ie < 0) ie = add_end(kTloopEnd);
  n = static_cast<int>(tri.size());
  std::vector<Node*>& el = a->succ->links;
  auto swap_names = [](Node* x, Node* y) {
    std::swap(x->name, y->name);
    std::swap(x->ext, y->ext);
  };
  if (ie != n - 1) {
    std::swap(tri[n - 1], tri[ie]);
    swap_names(el[ie], el[n - 1]);
    if (ib == n - 1) ib = ie;
  }
  if (ib != n - 2) {
    std::swap(tri[n - 2], tri[ib]);
    swap_names(el[ib], el[n - 2]);
  }
  const int empty = intern("");
  tri[n - 2].l = empty;
  tri[n - 1].r = empty;

  // Elements named like a variable are replaced by a copy of it.
  for (int i = 0; i < n; ++i) {
    auto it = defs_.find(tri[i].m);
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

  auto matches = [&](int s, int ctx) {
    if (ctx < 0) return true;
    auto it = defs_.find(ctx);
    if (it == defs_.end()) return s == ctx;
    for (Node* x : it->second->entry->succ->links)
      if (x->name == s) return true;
    return false;
  };
  std::vector<std::vector<char>> jm(n, std::vector<char>(n, 0));
  auto clear = [&] {
    for (auto& row : jm) std::fill(row.begin(), row.end(), 0);
  };
  // Rebuilds each element's successor (or predecessor) set from row i of
  // jm, sharing the set of an earlier element with the same row.
  auto make_links = [&](bool succ) {
    const int skip = succ ? n - 1 : n - 2;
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
  };

  const int last = n - 1, first = n - 2;
  for (int i = 0; i < n - 2; ++i)
    for (int j = 0; j < n - 2; ++j)
      if (matches(tri[j].m, tri[i].r) && matches(tri[i].m, tri[j].l)) jm[i][j] = 1;
  for (int j = 0; j < n - 2; ++j)
    if (matches(tri[j].m, tri[first].r)) jm[first][j] = 1;
  for (int i = 0; i < n - 2; ++i)
    if (matches(tri[i].m, tri[last].l)) jm[i][last] = 1;
  make_links(true);
  clear();
  for (int i = 0; i < n - 2; ++i)
    for (int j = 0; j < n - 2; ++j)
      if (matches(tri[i].m, tri[j].r) && matches(tri[j].m, tri[i].l)) jm[i][j] = 1;
  for (int j = 0; j < n - 2; ++j)
    if (matches(tri[j].m, tri[last].l)) jm[last][j] = 1;
  for (int i = 0; i < n - 2; ++i)
    if (matches(tri[i].m, tri[first].r)) jm[i][first] = 1;
  make_links(false);

  hd = el[first];
  tl = el[last];
  hd->name = kNoName;
  tl->name = kNoName;
  free_set(a->succ);
  a->succ = nullptr;
  free_set(a->pred);
  a->pred = nullptr;
  free_set(b->succ);
  b->succ = nullptr;
  free_set(b->pred);
  b->pred = nullptr;
}

}  // namespace ghtk::hparse
