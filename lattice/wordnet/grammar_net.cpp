#include "lattice/wordnet/grammar_net.h"

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::hparse {

Builder::Builder() {
  names_.push_back("");  // kNoName
  kEnter = intern("$$$HPARSE_ENTER");
  kExit = intern("$$$HPARSE_EXIT");
  kEnterExit = intern("$$$HPARSE_ENTEREXITNODE");
  kSubNet = intern("$$$HParse_SubNet");
  kWdBegin = intern("WD_BEGIN");
  kWdEnd = intern("WD_END");
  kTloopBegin = intern("TLOOP_BEGIN");
  kTloopEnd = intern("TLOOP_END");
  kEmpty = kNoName;
}

int Builder::intern(const std::string& s) {
  auto it = ids_.find(s);
  if (it != ids_.end()) return it->second;
  int id = static_cast<int>(names_.size());
  names_.push_back(s);
  ids_.emplace(s, id);
  return id;
}

// ------------------------------------------------------------ link sets

LinkSet* Builder::new_set(int size) {
  sets_.emplace_back();
  LinkSet* ls = &sets_.back();
  ls->max = size <= kChunk ? kChunk : size;
  return ls;
}

void Builder::free_set(LinkSet* ls) {
  if (ls && ls->nuse > 1) --ls->nuse;
}

// HTK keeps 3-slot sets when shrinking them and grows others exactly.
void Builder::resize(LinkSet* ls, int size) {
  if (size == 0) {
    ls->links.clear();
    ls->max = 0;
  } else if (ls->max != kChunk) {
    if (static_cast<int>(ls->links.size()) > size) ls->links.resize(size);
    ls->max = size;
  } else if (size > ls->max) {
    ls->max = size;
  }
}

bool Builder::linked(const LinkSet* ls, const Node* x) {
  return std::find(ls->links.begin(), ls->links.end(), x) != ls->links.end();
}

void Builder::append(LinkSet* ls, Node* x) {
  if (static_cast<int>(ls->links.size()) == ls->max)
    resize(ls, static_cast<int>(ls->max * 1.5 + 1));
  ls->links.push_back(x);
}

Node* Builder::create(int name, Node** on, int max_succ, int max_pred) {
  nodes_.emplace_back();
  Node* p = &nodes_.back();
  p->name = p->ext = name;
  p->succ = max_succ > 0 ? new_set(max_succ) : nullptr;
  p->pred = max_pred > 0 ? new_set(max_pred) : nullptr;
  p->chain = *on;
  *on = p;
  return p;
}

void Builder::free_node(Node* p) {
  free_set(p->succ);
  free_set(p->pred);
}

void Builder::join(Node* a, Node* b) {
  if (!linked(a->succ, b)) {
    append(a->succ, b);
    if (a->succ->nuse < 0) a->succ->nuse = -a->succ->nuse;
  }
  if (!linked(b->pred, a)) {
    append(b->pred, a);
    if (b->pred->nuse < 0) b->pred->nuse = -b->pred->nuse;
  }
}

// a gets the successor set of b's predecessors (all alternatives' tails
// share one set).
void Builder::tail_merge(Node* a, Node* b) {
  LinkSet* shared = b->pred->links[0]->succ;
  ++shared->nuse;
  free_set(a->succ);
  a->succ = shared;
  if (!linked(b->pred, a)) append(b->pred, a);
}

void Builder::head_merge(Node* a, Node* b) {
  LinkSet* shared = a->succ->links[0]->pred;
  ++shared->nuse;
  free_set(b->pred);
  b->pred = shared;
  if (!linked(a->succ, b)) append(a->succ, b);
}

// ------------------------------------------------------------ sub-networks

void Builder::define(int name, Net net) {
  remove_glue(net);
  nets_.push_back(net);
  defs_[name] = &nets_.back();
}

// A copy of proto whose link sets are shared exactly as in proto.
Net Builder::clone(const Net& proto) {
  Net c;
  for (Node* p = proto.chain; p; p = p->chain) {
    Node* q = create(p->name, &c.chain, 0, 0);
    q->ext = p->ext;
    p->clone = q;
  }
  auto copy_sets = [&](LinkSet* Node::*field, const char* what) {
    for (Node* p = proto.chain; p; p = p->chain) {
      Node* q = p->clone;
      LinkSet* src = p->*field;
      if (q->*field || !src) continue;
      LinkSet* ls = new_set(src->max);
      for (Node* x : src->links) ls->links.push_back(x->clone);
      q->*field = ls;
      if (src->nuse > 1) {
        int nx = 1;
        for (Node* p2 = proto.chain; p2; p2 = p2->chain) {
          if (p2 == p || p2->*field != src) continue;
          ++nx;
          if (p2->clone->*field)
            raise(3190, strf("CloneNetwork: Overwriting a %s linkset", what));
          p2->clone->*field = ls;
        }
        if (nx != src->nuse)
          raise(3190, strf("CloneNetwork: shared %s linkset count %d vs %d", what, nx, src->nuse));
        ls->nuse = src->nuse;
      }
    }
  };
  // HTK fixes successor and predecessor sets node by node; the two kinds
  // never interact, so doing all successors first gives the same sharing.
  copy_sets(&Node::succ, "succ");
  copy_sets(&Node::pred, "pred");
  c.entry = proto.entry->clone;
  c.exit = proto.exit->clone;
  return c;
}

// Puts sub-network sub in place of the variable node p.
void Builder::substitute(Net& sub, Node* p) {
  for (auto& x : p->pred->links)
    if (x == p) x = sub.exit;
  for (auto& x : p->succ->links)
    if (x == p) x = sub.entry;
  for (Node* pn : p->pred->links) {
    if (pn->succ->nuse > 0) {
      pn->succ->nuse = -pn->succ->nuse;
      for (auto& x : pn->succ->links)
        if (x == p) x = sub.entry;
    }
  }
  for (Node* pn : p->pred->links)
    if (pn->succ->nuse < 0) pn->succ->nuse = -pn->succ->nuse;
  for (Node* sn : p->succ->links) {
    if (sn->pred->nuse > 0) {
      sn->pred->nuse = -sn->pred->nuse;
      for (auto& x : sn->pred->links)
        if (x == p) x = sub.exit;
    }
  }
  for (Node* sn : p->succ->links)
    if (sn->pred->nuse < 0) sn->pred->nuse = -sn->pred->nuse;
  free_set(sub.entry->pred);
  free_set(sub.exit->succ);
  sub.entry->pred = p->pred;
  ++sub.entry->pred->nuse;
  sub.exit->succ = p->succ;
  ++sub.exit->succ->nuse;
}

// Replaces every variable node by a copy of its definition; the chain
// comes out reversed, each copy's nodes where the variable was.
void Builder::expand_subnets(Node** chain_head) {
  Node* p = *chain_head;
  *chain_head = nullptr;
  while (p) {
    if (p->ext == kSubNet) {
      auto it = defs_.find(p->name);
      if (it == defs_.end())
        raise(3130, "ExpandSubNetDefs: Variable " + name(p->name) + " is undefined");
      Net sub = clone(*it->second);
      substitute(sub, p);
      Node* q = sub.chain;
      while (q->chain) q = q->chain;
      q->chain = p->chain;
      free_node(p);
      p = sub.chain;
    } else {
      Node* q = p->chain;
      p->chain = *chain_head;
      *chain_head = p;
      p = q;
    }
  }
}

// ------------------------------------------------------------ glue removal

void Builder::delete_link(Node* x, LinkSet* ls) {
  auto it = std::find(ls->links.begin(), ls->links.end(), x);
  if (it != ls->links.end()) ls->links.erase(it);
}

// from and to may be the same set (HTK then doubles its links; the
// indices below keep that behaviour).
LinkSet* Builder::merge_links(LinkSet* from, LinkSet* to) {
  for (size_t i = 0; i < from->links.size(); ++i) delete_link(from->links[i], to);
  std::vector<Node*> add = from->links;
  int nf = static_cast<int>(add.size()), nt = static_cast<int>(to->links.size());
  if (nf > to->max - nt) {
    LinkSet* n = new_set(static_cast<int>((nf + nt) * 1.5));
    n->links = to->links;
    to = n;
  }
  to->links.insert(to->links.end(), add.begin(), add.end());
  return to;
}

// A glue node goes when all its successors or all its predecessors are
// real nodes, or it has one of each.
bool Builder::can_compact(const Node* p) {
  auto real = [](const LinkSet* ls) {
    return std::all_of(ls->links.begin(), ls->links.end(),
                       [](const Node* n) { return n->name != kNoName; });
  };
  if (real(p->succ) || real(p->pred)) return true;
  return p->succ->links.size() == 1 && p->pred->links.size() == 1;
}

// Links p's predecessors directly to its successors, keeping sharing.
void Builder::compact(Node* p) {
  delete_link(p, p->succ);
  // Iterate over copies: the sets may change while we walk them.
  std::vector<Node*> preds = p->pred->links;
  for (Node* pn : preds) {
    if (pn == p) continue;
    if (pn->succ->links.size() == 1) {
      free_set(pn->succ);
      pn->succ = p->succ;
      ++pn->succ->nuse;
    } else if (pn->succ->nuse > 1) {
      LinkSet* old = pn->succ;
      delete_link(p, pn->succ);
      pn->succ = merge_links(p->succ, pn->succ);
      pn->succ->nuse = -old->nuse;
      for (Node* pn2 : p->pred->links)
        if (pn2->succ == old) pn2->succ = pn->succ;
      if (old != pn->succ) free_set(old);
    } else if (pn->succ->nuse == 1) {
      delete_link(p, pn->succ);
      pn->succ = merge_links(p->succ, pn->succ);
    }
  }
  for (Node* pn : p->pred->links)
    if (pn->succ->nuse < 0) pn->succ->nuse = -pn->succ->nuse;

  delete_link(p, p->pred);
  std::vector<Node*> succs = p->succ->links;
  for (Node* sn : succs) {
    if (sn->pred->links.size() == 1) {
      free_set(sn->pred);
      sn->pred = p->pred;
      ++sn->pred->nuse;
    } else if (sn->pred->nuse > 1) {
      LinkSet* old = sn->pred;
      delete_link(p, sn->pred);
      sn->pred = merge_links(p->pred, sn->pred);
      sn->pred->nuse = -old->nuse;
      for (Node* sn2 : p->succ->links)
        if (sn2->pred == old) sn2->pred = sn->pred;
      if (old != sn->pred) free_set(old);
    } else if (sn->pred->nuse == 1) {
      delete_link(p, sn->pred);
      sn->pred = merge_links(p->pred, sn->pred);
    }
  }
  for (Node* sn : p->succ->links)
    if (sn->pred->nuse < 0) sn->pred->nuse = -sn->pred->nuse;
}

void Builder::remove_glue(Net& net) {
  if (net.entry->name == kNoName) net.entry->name = kEnterExit;
  if (net.exit->name == kNoName) net.exit->name = kEnterExit;
  int glue_left = 0;
  bool changed = false, remove_all = false;
  do {
    if (glue_left > 0 && !changed) remove_all = true;
    glue_left = 0;
    changed = false;
    Node* p = net.chain;
    net.chain = nullptr;
    while (p) {
      bool removed = false;
      if (p->name == kNoName) {
        if (remove_all || can_compact(p)) {
          compact(p);
          Node* q = p;
          p = p->chain;
          free_node(q);
          removed = changed = true;
        } else {
          ++glue_left;
        }
      }
      if (!removed) {
        Node* q = p->chain;
        p->chain = net.chain;
        net.chain = p;
        p = q;
      }
    }
  } while (glue_left != 0);
  if (net.entry->name == kEnterExit) net.entry->name = kNoName;
  if (net.exit->name == kEnterExit) net.exit->name = kNoName;
}

// Drops nodes (other than entry and exit) without successors or
// predecessors, until none is left.
void Builder::remove_discon(Net& net) {
  bool changed;
  do {
    changed = false;
    Node* p = net.chain;
    net.chain = nullptr;
    while (p) {
      bool removed = false;
      if (p != net.entry && p != net.exit &&
          (!p->succ || !p->pred || p->succ->links.empty() || p->pred->links.empty())) {
        if (p->succ)
          for (Node* s : std::vector<Node*>(p->succ->links)) delete_link(p, s->pred);
        if (p->pred)
          for (Node* s : std::vector<Node*>(p->pred->links)) delete_link(p, s->succ);
        Node* q = p;
        p = p->chain;
        free_node(q);
        removed = changed = true;
      }
      if (!removed) {
        Node* q = p->chain;
        p->chain = net.chain;
        net.chain = p;
        p = q;
      }
    }
  } while (changed);
}

}  // namespace ghtk::hparse
