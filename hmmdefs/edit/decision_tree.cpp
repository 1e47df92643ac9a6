#include "hmmdefs/edit/decision_tree.h"

#include <cctype>
#include <cmath>
#include <optional>

#include "hmmdefs/edit/context_models.h"
#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/edit/token_source.h"
#include "hmmdefs/edit/tying.h"
#include "hmmdefs/model/clone.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"

namespace ghtk {

constexpr int T_CLUSTERS = 0x0100;

bool TreeQuestion::matches(const std::string& model_name) const {
  for (const std::string& p : patterns)
    if (pattern_match(model_name, p)) return true;
  return false;
}

std::vector<std::string> question_patterns(const std::string& pattern) {
  std::vector<std::string> out;
  const size_t open = pattern.find('{'), close = pattern.rfind('}');
  if (open == std::string::npos) raise(2660, "LoadQuestion: no { in itemlist");
  if (close == std::string::npos || close < open) raise(2660, "LoadQuestion: no } in itemlist");
  auto space = [&](size_t p) { return std::isspace(static_cast<unsigned char>(pattern[p])); };
  size_t p = open + 1;
  while (p < close) {
    while (p < close && space(p)) ++p;
    std::string pat;
    if (pattern[p] == '"' || pattern[p] == '\'') {
      pat = parse_string(pattern, p).value_or("");
    } else {
      const size_t e = pattern.find_first_of(" \t\n,.)}", p);
      pat = pattern.substr(p, e - p);
      p = e;
    }
    while (p < close && space(p)) ++p;
    if (p < close && pattern[p] != ',') raise(2660, "LoadQuestion: missing , in itemlist");
    ++p;
    out.insert(out.begin(), pat);
  }
  return out;
}

void TreeClustering::add_question(TreeQuestion q) {
  for (const TreeQuestion& o : questions_)
    if (o.name == q.name) raise(2661, strf("LoadQuestion: Question name %s invalid", q.name.c_str()));
  questions_.push_back(std::move(q));
}

// One TB command's clustering (HTK's BuildTree and its helpers).
struct TreeClustering::Cluster {
  const TreeClustering& tc;
  const ItemList& items;
  DecisionTree& tree;
  int width;
  std::vector<int> acc_of;   // per cluster item: its Gaussian's statistics (-1: none)
  std::vector<Acc> accs;
  std::vector<char> ans;
  Acc yes, no;
  float occs[2] = {0, 0};
  float cprob = 0;
  int num_clust = 1;
  int leaf = 0;

  Cluster(const TreeClustering& t, const ItemList& l, DecisionTree& tr, int w)
      : tc(t), items(l), tree(tr), width(w), acc_of(l.items.size(), -1), ans(l.items.size(), 0) {
    yes.sum.assign(w, 0), yes.sqr.assign(w, 0), no.sum.assign(w, 0), no.sqr.assign(w, 0);
    // InitTreeAccs: the Gaussian's statistics from its mean, variance and
    // the state's occupation, once per Gaussian.
    std::unordered_map<const MixPdf*, int> seen;
    for (size_t i = 0; i < l.items.size(); ++i) {
      const StateInfo* si = tc.state_of(l.items[i]);
      const MixtureElem& me = si->streams[0].mix[0];
      auto occ = tc.occ_.find(si);
      float x = occ == tc.occ_.end() ? 0.0f : occ->second;
      auto it = seen.find(me.pdf.get());
      if (it != seen.end()) {
        acc_of[i] = it->second;
        continue;
      }
      if (!(x > 0.0f)) continue;
      Acc a;
      x *= me.weight;
      a.occ = x;
      for (int k = 0; k < w; ++k) {
        const float m = me.pdf->mean->v[k], v = me.pdf->var->v[k];
        a.sum.push_back(m * x);
        a.sqr.push_back((v + m * m) * x);
      }
      seen.emplace(me.pdf.get(), static_cast<int>(accs.size()));
      acc_of[i] = static_cast<int>(accs.size());
      accs.push_back(std::move(a));
    }
  }

  static void zero(Acc& a) {
    std::fill(a.sum.begin(), a.sum.end(), 0.0f);
    std::fill(a.sqr.begin(), a.sqr.end(), 0.0f);
    a.occ = 0;
  }
  static float prob(const Acc& a) {
    double p = 0.0;
    if (a.occ > 0.0f) {
      for (size_t k = 0; k < a.sum.size(); ++k) {
        const double variance = (a.sqr[k] - (a.sum[k] * a.sum[k] / a.occ)) / a.occ;
        if (variance <= MINLARG) return static_cast<float>(LZERO);
        p += -0.5 * a.occ * (1.0 + std::log(2.0 * M_PI * variance));
      }
    }
    return static_cast<float>(p);
  }
  void add(int item, bool to_yes) {
    if (acc_of[item] < 0) return;
    const Acc& a = accs[acc_of[item]];
    Acc& t = to_yes ? yes : no;
    t.occ += a.occ;
    for (int k = 0; k < width; ++k) t.sum[k] += a.sum[k], t.sqr[k] += a.sqr[k];
  }
  // ClusterLogL, of the whole cluster or (split) of its yes and no parts.
  float log_l(const std::vector<int>& clist, bool split) {
    zero(no);
    if (split) zero(yes);
    for (int c : clist) add(c, split && ans[c]);
    float p = prob(no);
    if (split) p += prob(yes);
    occs[0] = no.occ;
    occs[1] = split ? yes.occ : 0.0f;
    return p;
  }
  void answer(const std::vector<int>& clist, int q) {
    for (int c : clist) ans[c] = 0;
    if (q < 0) return;
    for (int c : clist) ans[c] = tc.questions_[q].models.count(items.items[c].hmm) ? 1 : 0;
  }
  void valid_prob(TreeNode& n) {
    n.t_prob = log_l(n.clist, false);
    n.occ = occs[0];
    int qbest = -1;
    float best = n.t_prob;
    for (int q = 0; q < static_cast<int>(tc.questions_.size()); ++q) {
      answer(n.clist, q);
      float s = log_l(n.clist, true);
      if (n.occ <= 0.0f ||
          (tc.outlier_ >= 0.0f && (occs[0] < tc.outlier_ || occs[1] < tc.outlier_)))
        s = n.t_prob;
      if (s > best) best = s, qbest = q;
    }
    n.s_prob = best;
    n.quest = qbest;
  }
  int new_node(int parent) {
    tree.nodes.emplace_back();
    tree.nodes.back().parent = parent;
    return static_cast<int>(tree.nodes.size()) - 1;
  }
  void split(int ni) {
    if (tree.nodes[ni].quest < 0) return;
    cprob += tree.nodes[ni].s_prob - tree.nodes[ni].t_prob;
    answer(tree.nodes[ni].clist, tree.nodes[ni].quest);
    const int y = new_node(ni), n = new_node(ni);
    TreeNode& node = tree.nodes[ni];
    node.yes = y, node.no = n;
    for (int c : node.clist) {
      std::vector<int>& to = ans[c] ? tree.nodes[y].clist : tree.nodes[n].clist;
      to.insert(to.begin(), c);
    }
    node.clist.clear();
    tree.nodes[y].next = n, tree.nodes[n].prev = y;
    tree.nodes[n].next = node.next, tree.nodes[y].prev = node.prev;
    if (node.next >= 0) tree.nodes[node.next].prev = n;
    if (node.prev < 0) leaf = y;
    else tree.nodes[node.prev].next = y;
    ++num_clust;
  }
  int best_split(float thresh) const {
    int best = -1;
    float imp = 0.0f;
    for (int n = leaf; n >= 0; n = tree.nodes[n].next) {
      const float s = tree.nodes[n].s_prob - tree.nodes[n].t_prob;
      if (s > imp && s > thresh) best = n, imp = s;
    }
    return best;
  }
  // HTK's label of a node in traces: " ROOT " or "snum[Y|N]" of its parent.
  std::string label(int ni) const {
    const int p = tree.nodes[ni].parent;
    if (p < 0) return " ROOT ";
    return strf("%3d[%c]", tree.nodes[p].snum, tree.nodes[p].yes == ni ? 'Y' : 'N');
  }
  void merge_node(int ni, float thresh, Reporter& rep) {
    float min_cost = thresh;
    int min = -1;
    for (int p = tree.nodes[ni].next; p >= 0; p = tree.nodes[p].next) {
      std::vector<int> comb = tree.nodes[ni].clist;
      comb.insert(comb.end(), tree.nodes[p].clist.begin(), tree.nodes[p].clist.end());
      const float cost = tree.nodes[ni].t_prob + tree.nodes[p].t_prob - log_l(comb, false);
      if (cost < min_cost) min_cost = cost, min = p;
    }
    if (!(min_cost < thresh)) return;
    TreeNode& node = tree.nodes[ni];
    TreeNode& m = tree.nodes[min];
    if (rep.tracing(T_DET))
      rep.printf("    BestM  %s (%.3f,%.1f) + %s (%.3f,%.1f)   Imp -%4.1f\n", label(ni).c_str(),
                 node.t_prob / node.occ, node.occ, label(min).c_str(), m.t_prob / m.occ, m.occ,
                 min_cost);
    node.clist.insert(node.clist.end(), m.clist.begin(), m.clist.end());
    node.t_prob += m.t_prob - min_cost;
    node.occ += m.occ;
    TreeNode& par = tree.nodes[m.parent];
    if (par.yes == min) par.yes = ni;
    else if (par.no == min) par.no = ni;
    if (m.prev >= 0) tree.nodes[m.prev].next = m.next;
    if (m.next >= 0) tree.nodes[m.next].prev = m.prev;
    --num_clust;
    cprob -= min_cost;
  }
};

namespace {

void trace_state_line(Reporter& rep, const char* what, const DecisionTree& t, int n, float cprob,
                      float occ, const char* verb) {
  rep.printf(" %s %3s[%d] : %d %s LogL=%6.3f occ=%4.1f\n", what, t.base.c_str(), t.state, n, verb,
             cprob / occ, occ);
}

}  // namespace

void TreeClustering::build(HmmSet& hs, const ItemList& l, float thresh, const std::string& root,
                           bool use_leaf_stats, Reporter& rep) {
  const Item& first = l.items.front();
  for (const Item& it : l.items) {
    const StreamElem& se = state_of(it)->streams[0];
    if (se.num_mix() != 1 || se.mix[0].pdf->ckind != CovKind::Diag)
      raise(2663, "ChkTreeObject: TB only valid for 1 mix diagonal covar models");
  }
  DecisionTree tree;
  tree.base = base_phone(first.hmm->name);
  tree.state = first.state;
  for (const Item& it : l.items) {
    if (base_phone(it.hmm->name) != tree.base)
      rep.warning(2663, strf("CreateTree: different base phone %s in item list",
                             base_phone(it.hmm->name).c_str()));
    if (it.state != first.state) raise(2663, "CreateTree: attempt to cluster different states");
  }
  Cluster c(*this, l, tree, hs.opts.swidth.empty() ? hs.opts.vec_size : hs.opts.swidth[0]);
  tree.nodes.emplace_back();
  for (int i = 0; i < static_cast<int>(l.items.size()); ++i)
    tree.nodes[0].clist.insert(tree.nodes[0].clist.begin(), i);
  c.cprob = tree.nodes[0].t_prob = c.log_l(tree.nodes[0].clist, false);
  tree.nodes[0].occ = c.occs[0];
  const int num_items = static_cast<int>(l.items.size());
  if (rep.tracing(T_IND)) trace_state_line(rep, "Start", tree, num_items, c.cprob, tree.nodes[0].occ, " have");
  c.valid_prob(tree.nodes[0]);
  int snum = 0;
  for (int n = c.best_split(thresh); n >= 0; n = c.best_split(thresh)) {
    tree.nodes[n].snum = snum++;
    if (rep.tracing(T_DET)) {
      const TreeNode& nd = tree.nodes[n];
      rep.printf("\n  Split %s == %-3d (%.1f)\n", c.label(n).c_str(), nd.snum, nd.occ);
      rep.printf("          %20s   LogL %7.3f -> %7.3f  Imp %.2f\n",
                 questions_[nd.quest].name.c_str(), nd.t_prob / nd.occ, nd.s_prob / nd.occ,
                 nd.s_prob - nd.t_prob);
    }
    c.split(n);
    const int y = tree.nodes[n].yes, no = tree.nodes[n].no;
    c.valid_prob(tree.nodes[y]);
    c.valid_prob(tree.nodes[no]);
  }
  tree.size = snum;
  const float root_occ = tree.nodes[0].occ;
  if (rep.tracing(T_IND)) {
    rep.print("\n");
    trace_state_line(rep, "Via  ", tree, c.num_clust, c.cprob, root_occ, "gives");
  }
  for (int n = c.leaf; n >= 0; n = tree.nodes[n].next) c.merge_node(n, thresh, rep);
  total_items_ += num_items;
  total_clust_ += c.num_clust;
  if (rep.tracing(T_IND)) {
    rep.print("\n");
    trace_state_line(rep, "End  ", tree, c.num_clust, c.cprob, root_occ, "gives");
  }
  // TieLeafNodes.
  if (rep.tracing(T_CLUSTERS)) rep.printf("\n Nodes for %s\n", root.c_str());
  const ParamVec* vfloor = hs.var_floor(1);
  int clidx = c.num_clust;
  for (int n = c.leaf; n >= 0; n = tree.nodes[n].next) {
    TreeNode& node = tree.nodes[n];
    c.log_l(node.clist, false);
    const std::string name = root + std::to_string(clidx--);
    ItemList tie;
    tie.type = 's';
    for (int ci : node.clist) tie.items.insert(tie.items.begin(), l.items[ci]);
    tie_items(hs, tie, name, rep);
    node.macro = name;
    if (use_leaf_stats) {
      MixPdf& mp = *hs.find_macro('s', name)->state->streams[0].mix[0].pdf;
      for (int k = 0; k < c.width; ++k) {
        const float mean = c.no.sum[k] / c.no.occ;
        float var = c.no.sqr[k] / c.no.occ - mean * mean;
        if (vfloor && var < vfloor->v[k]) var = vfloor->v[k];
        mp.mean->v[k] = mean;
        mp.var->v[k] = var;
      }
    }
    node.clist.clear();
  }
  if (rep.tracing(T_BID))
    rep.printf("\n TB: Stats %d->%d [%.1f%%]  { %d->%d [%.1f%%] total }\n", num_items, c.num_clust,
               static_cast<float>(c.num_clust) * 100.0f / static_cast<float>(num_items),
               total_items_, total_clust_,
               static_cast<float>(total_clust_) * 100.0f / static_cast<float>(total_items_));
  trees_.push_back(std::move(tree));
}


void TreeClustering::load_trees(const std::string& text, const HmmSet& hs) {
  TokenSource src{text};
  std::string info;
  bool more = src.next(info);
  const size_t before = questions_.size();
  while (more && info == "QS") {
    TreeQuestion q;
    if (!src.next(q.name)) break;
    q.patterns = question_patterns(src.line());
    add_question(std::move(q));
    more = src.next(info);
  }
  if (questions_.size() == before && questions_.empty())
    raise(2660, "LoadTreesCommand: Questions Expected");
  auto question = [&](const std::string& name) {
    for (size_t i = 0; i < questions_.size(); ++i)
      if (questions_[i].name == name) return static_cast<int>(i);
    raise(2661, strf("LoadTree: Question %s not recognised", name.c_str()));
  };
  auto macro = [&](const std::string& name) {
    if (!hs.find_macro('s', name)) raise(2661, strf("LoadTree: Macro %s not recognised", name.c_str()));
    return name;
  };
  for (; more; more = src.next(info)) {
    DecisionTree tree;
    const size_t br = info.find('[');
    if (info.back() != ']' || br == std::string::npos)
      raise(7399, strf("LoadTree: trees of whole models (%s) are not supported", info.c_str()));
    tree.base = info.substr(0, br);
    const auto st = parse_long(info.substr(br + 1, info.size() - br - 2));
    if (!st) raise(2660, strf("LoadTree: Cannot parse tree state %s", info.c_str()));
    tree.state = static_cast<int>(*st);
    tree.nodes.emplace_back();
    tree.nodes[0].snum = 0;
    std::string tok;
    src.next(tok);
    if (tok != "{") {
      tree.nodes[0].macro = macro(tok);
    } else {
      int nt = 0;
      while (src.next(tok) && tok != "}") {
        ++tree.size;
        const long n = parse_long(tok).value_or(0);
        std::string qname, no, yes;
        src.next(qname), src.next(no), src.next(yes);
        int ni = -1;
        for (size_t k = 0; k < tree.nodes.size(); ++k)
          if (tree.nodes[k].snum == -n && tree.nodes[k].yes < 0 && tree.nodes[k].macro.empty())
            ni = static_cast<int>(k);
        if (ni < 0) raise(2661, strf("LoadTree: Node %ld not in tree", n));
        tree.nodes[ni].quest = question(qname);
        for (const std::string* child : {&yes, &no}) {
          TreeNode c;
          c.parent = ni;
          if (auto num = parse_long(*child)) c.snum = static_cast<int>(-*num);
          else c.macro = macro(*child), c.snum = --nt;
          tree.nodes.push_back(c);
          (child == &yes ? tree.nodes[ni].yes : tree.nodes[ni].no) = static_cast<int>(tree.nodes.size()) - 1;
        }
      }
    }
    trees_.push_back(std::move(tree));
  }
}

std::string TreeClustering::format_trees() const {
  std::string out;
  for (const TreeQuestion& q : questions_) {
    out += "QS " + rewrite_string(q.name, '\'') + " { " + rewrite_string(q.patterns[0], '"');
    for (size_t i = 1; i < q.patterns.size(); ++i) out += "," + rewrite_string(q.patterns[i], '"');
    out += " }\n";
  }
  out += "\n";
  for (const DecisionTree& t : trees_) {
    out += strf("%s[%d]\n", rewrite_string(t.base).c_str(), t.state);
    if (t.size == 0) {
      out += "   " + rewrite_string(t.nodes[0].macro, '"') + "\n\n";
      continue;
    }
    std::vector<const TreeNode*> by_snum(t.size, nullptr);
    for (const TreeNode& n : t.nodes)
      if (n.yes >= 0 && n.snum >= 0) by_snum[n.snum] = &n;
    out += "{\n";
    auto child = [&](int c) {
      const TreeNode& n = t.nodes[c];
      return n.yes >= 0 ? strf("  %5d    ", -n.snum)
                        : strf(" %9s ", rewrite_string(n.macro, '"').c_str());
    };
    for (int i = 0; i < t.size; ++i) {
      const TreeNode& n = *by_snum[i];
      out += strf(" %3d %24s ", -i, rewrite_string(questions_[n.quest].name, '\'').c_str());
      out += child(n.no) + child(n.yes) + "\n";
    }
    out += "}\n\n";
  }
  return out;
}

void TreeClustering::add_unseen(HmmSet& hs, const std::vector<HmmListEntry>& list,
                                Reporter& rep) const {
  HmmSet target;
  for (const HmmListEntry& e : list) target.add_hmm(e.logical, e.physical);
  for (MacroEntry* m : target.table_order()) {
    if (m->type != 'l') continue;
    if (MacroEntry* have = hs.find_macro('l', m->name)) {
      m->hmm = have->hmm;
      continue;
    }
    if (rep.tracing(T_DET)) rep.printf("   Synth %-11s", m->name.c_str());
    const std::string phone = base_phone(m->name);
    const HmmDef* proto = nullptr;
    for (const HmmDef* h : hs.physical_hmms())
      if (!proto && base_phone(h->name) == phone) proto = h;
    if (!proto) raise(2662, strf("FindProtoModel: no proto for %s in hSet", m->name.c_str()));
    auto h = std::make_shared<HmmDef>();
    h->name = m->name;
    h->num_states = proto->num_states;
    h->dur = proto->dur;
    HmmDef copy;
    clone_hmm_shared(*proto, copy);
    h->trans = copy.trans;
    h->states.assign(proto->num_states, nullptr);
    for (int i = 2; i < proto->num_states; ++i) {
      const DecisionTree* tree = nullptr;
      for (const DecisionTree& t : trees_)
        if (!tree && t.base == phone && t.state == i) tree = &t;
      if (!tree)
        raise(2662, strf("AssignStructure: cannot find tree for %s state %d", m->name.c_str(), i));
      int n = 0;
      while (tree->nodes[n].yes >= 0)
        n = questions_[tree->nodes[n].quest].matches(m->name) ? tree->nodes[n].yes
                                                              : tree->nodes[n].no;
      if (rep.tracing(T_DET)) rep.printf(" [%d] =~s %-10s ", i, tree->nodes[n].macro.c_str());
      h->states[i - 1] = hs.find_macro('s', tree->nodes[n].macro)->state;
    }
    if (rep.tracing(T_DET)) rep.print("\n");
    m->hmm = h;
  }
  for (MacroEntry* m : target.table_order())
    if (m->type == 'h') m->hmm = target.find_macro('l', m->name)->hmm;
  for (MacroEntry* m : target.table_order())
    if (m->type == 'h') m->hmm->nuse = 0;
  for (MacroEntry* m : target.table_order())
    if (m->type == 'l') ++m->hmm->nuse;
  hs.swap_models(target);
}

}  // namespace ghtk
