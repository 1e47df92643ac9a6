// HParse network -> SLF lattice (and the V1.x compatibility dictionary).
#include <cmath>
#include <functional>
#include <set>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "lattice/wordnet/grammar_net.h"

namespace ghtk::hparse {

NodeInfo* Builder::new_info(NodeType t) {
  infos_.emplace_back();
  infos_.back().type = t;
  return &infos_.back();
}

namespace {

void label_internal(Node* p) {
  NodeInfo* ni = p->info;
  if (ni->type == NodeType::Unknown) {
    ni->type = NodeType::WdInternal;
    if (!ni->seen) {
      ni->seen = true;
      for (Node* s : p->succ->links) label_internal(s);
    }
  } else if (ni->type != NodeType::WdEnd && ni->type != NodeType::WdInternal) {
    raise(3131, "LabelInternal: incorrect WD_BEGIN/WD_END node connection");
  }
}

// The lattice node a word-begin node stands for: its word-end node.
int word_begin_num(Node* p) {
  for (int guard = 0; p; ++guard) {
    if (p->info->type == NodeType::WdEnd) return p->info->num;
    if (p->succ->links.empty() || guard > 1000000)
      raise(3131, "GenerateLattice: WD_BEGIN without WD_END");
    p = p->succ->links[0];
  }
  raise(3131, "GenerateLattice: WD_BEGIN without WD_END");
}

}  // namespace

CompiledGrammar Builder::to_lattice(Net& net, bool compat, Reporter* rep) {
  CompiledGrammar out;
  // Node types; a shared successor set becomes a !NULL node.
  for (Node* p = net.chain; p; p = p->chain) {
    NodeType t = NodeType::Unknown;
    if (compat && p->name == kWdBegin) t = NodeType::WdBegin;
    else if (compat && p->name == kWdEnd) t = NodeType::WdEnd;
    else if (p->name == kEnter || p->name == kExit) t = NodeType::Null;
    p->info = new_info(t);
    if (p->succ->nuse > 1) p->succ->info = new_info(NodeType::Null);
  }
  if (compat) {
    int nb = 0, ne = 0;
    for (Node* p = net.chain; p; p = p->chain) {
      if (p->name == kWdBegin) ++nb;
      if (p->name == kWdEnd) ++ne;
    }
    if (nb != ne)
      raise(3131, strf("FindNodeTypes: Different num WD_BEGIN (%d) & WD_END nodes (%d)", nb, ne));
    out.num_word_begin = nb;
    if (nb > 0) {
      for (Node* p = net.chain; p; p = p->chain)
        if (p->name == kWdBegin)
          for (Node* s : p->succ->links) label_internal(s);
      for (Node* p = net.chain; p; p = p->chain) p->info->seen = false;
      for (Node* p = net.chain; p; p = p->chain)
        if (p->name == kWdBegin)
          for (Node* s : p->succ->links)
            if (s->info->type != NodeType::WdInternal)
              raise(3131, "FindNodeTypes: incorrect WD_BEGIN node connection");
    }
  }
  for (Node* p = net.chain; p; p = p->chain)
    if (p->info->type == NodeType::Unknown) p->info->type = NodeType::WdExternal;

  if (compat && out.num_word_begin > 0) {
    // Words bracketed by WD_BEGIN/WD_END: walk back from each word end,
    // one pronunciation per path; other nodes are one-unit words.
    std::set<int> done;
    std::function<void(Node*, Node*)> expand = [&](Node* p, Node* history) {
      if (p->info->type == NodeType::WdBegin) {
        Pronunciation pr;
        pr.word = name(p->ext);
        for (Node* h = history; h; h = h->info->history) pr.units.push_back(name(h->name));
        out.dict.add(pr);
        return;
      }
      p->info->history = history;
      for (Node* q : p->pred->links) expand(q, p);
    };
    for (Node* p = net.chain; p; p = p->chain) {
      if (p->info->type != NodeType::WdEnd) continue;
      if (!done.insert(p->ext).second) {
        if (rep) rep->warning(3132, "GenerateDict: Word " + name(p->ext) +
                                        " already in dictionary: ignored");
        continue;
      }
      for (Node* q : p->pred->links) expand(q, nullptr);
    }
    std::set<int> externals;
    for (Node* p = net.chain; p; p = p->chain) {
      if (p->info->type != NodeType::WdExternal) continue;
      if (done.count(p->name) || externals.count(p->name)) {
        if (rep) rep->warning(3132, "GenerateDict: Word " + name(p->name) +
                                        " already in dictionary: ignored");
        continue;
      }
      externals.insert(p->name);
      Pronunciation pr;
      pr.word = name(p->name);
      pr.units = {pr.word};
      pr.outsym = p->ext == kNoName ? "" : name(p->ext);
      pr.has_outsym = pr.outsym != pr.word;
      out.dict.add(pr);
    }
  }

  auto output = [](const NodeInfo* ni) {
    return ni->type == NodeType::WdExternal || ni->type == NodeType::WdEnd ||
           ni->type == NodeType::Null;
  };
  auto is_word = [](const NodeInfo* ni) {
    return ni->type == NodeType::WdExternal || ni->type == NodeType::WdEnd;
  };
  // Number the nodes: each output node, then (once) its shared set's node.
  Lattice& lat = out.lattice;
  int nn = 0;
  for (Node* p = net.chain; p; p = p->chain) {
    NodeInfo* ni = p->info;
    if (!output(ni)) continue;
    ni->num = nn++;
    SlfNode node;
    if (ni->type == NodeType::WdEnd) node.word = name(p->ext);
    else if (ni->type == NodeType::WdExternal) node.word = name(p->name);
    lat.nodes.push_back(node);
    NodeInfo* ni2 = p->succ->info;
    if (ni2 && !ni2->seen) {
      ni2->num = nn++;
      ni2->seen = true;
      lat.nodes.push_back(SlfNode());
    }
  }
  for (Node* p = net.chain; p; p = p->chain)
    if (is_word(p->info) && p->succ->info) p->succ->info->seen = false;
  for (Node* p = net.chain; p; p = p->chain)
    if (p->info->type == NodeType::WdBegin) p->info->num = word_begin_num(p);

  // A link to a node that is no longer on the network's chain (HTK's own
  // builder can leave one on very deeply nested grammars) is an error, not
  // a crash.
  for (Node* p = net.chain; p; p = p->chain)
    if (p->succ)
      for (Node* s : p->succ->links)
        if (!s->info)
          raise(3131, "GenerateLattice: network refers to a removed node (grammar too deeply "
                      "nested for HParse's network builder)");
  auto add_link = [&](int s, int e, double lm) {
    SlfLink l;
    l.start = s;
    l.end = e;
    l.lm = lm;
    lat.links.push_back(l);
  };
  for (Node* p = net.chain; p; p = p->chain) {
    NodeInfo* ni = p->info;
    if (!(is_word(ni) || (ni->type == NodeType::Null && p->succ))) continue;
    NodeInfo* ni2 = p->succ->info;
    const double lm = -std::log(static_cast<double>(p->succ->links.size()));
    if (ni2) {
      add_link(ni->num, ni2->num, 0.0);
      if (!ni2->seen) {
        for (Node* s : p->succ->links) add_link(ni2->num, s->info->num, lm);
        ni2->seen = true;
      }
    } else {
      for (Node* s : p->succ->links) add_link(ni->num, s->info->num, lm);
    }
  }
  for (const auto& l : lat.links)
    if (l.start < 0 || l.start >= nn || l.end < 0 || l.end >= nn)
      raise(3131, "GenerateLattice: network is not properly connected");
  lat.has_lm = true;
  return out;
}

}  // namespace ghtk::hparse
