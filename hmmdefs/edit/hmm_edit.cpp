#include "hmmdefs/edit/hmm_edit.h"

#include <cctype>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/model/itemlist.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

constexpr int T_BID = 0x0007, T_IND = 0x0006, T_DET = 0x0004, T_MAC = 0x0040;

// Deep copies, as HTK's Clone* with sharing off: the copy is no macro and
// shares nothing.
VecPtr clone_vec(const VecPtr& v) {
  if (!v) return nullptr;
  auto c = std::make_shared<ParamVec>(*v);
  c->macro.clear();
  return c;
}

MixPdfPtr clone_pdf(const MixPdf& p) {
  auto c = std::make_shared<MixPdf>(p);
  c->macro.clear();
  c->mean = clone_vec(p.mean);
  c->var = clone_vec(p.var);
  if (p.inv) {
    c->inv = std::make_shared<TriMat>(*p.inv);
    c->inv->macro.clear();
  }
  return c;
}

StatePtr clone_state(const StateInfo& s) {
  auto c = std::make_shared<StateInfo>(s);
  c->macro.clear();
  for (StreamElem& se : c->streams)
    for (MixtureElem& me : se.mix) me.pdf = clone_pdf(*me.pdf);
  c->weights = clone_vec(s.weights);
  c->dur = clone_vec(s.dur);
  return c;
}

// Gives `name` (type t) to the structure in e's pointer fields.
MacroEntry& new_macro(HmmSet& hs, char t, const std::string& name, std::string& macro_field) {
  if (!macro_field.empty())
    if (MacroEntry* old = hs.find_macro(t, macro_field)) hs.delete_macro(*old);
  MacroEntry& e = hs.add_macro(t, name, 0);
  macro_field = name;
  return e;
}

void forget_macro(HmmSet& hs, char t, std::string& macro_field) {
  if (macro_field.empty()) return;
  if (MacroEntry* m = hs.find_macro(t, macro_field)) hs.delete_macro(*m);
  macro_field.clear();
}

}  // namespace

void HmmEditor::skip_space() {
  while (pos_ < text_->size() && std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
}

std::string HmmEditor::read_string(const char* what) {
  skip_space();
  std::optional<std::string> s = parse_string(*text_, pos_);
  if (!s) raise(2650, strf("ChkedAlpha: String read error - %s", what));
  return *s;
}

int HmmEditor::read_int(const char* what, int lo, int hi) {
  skip_space();
  const size_t start = pos_;
  while (pos_ < text_->size() && !std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
  auto v = parse_long(text_->substr(start, pos_ - start));
  if (!v) raise(2650, strf("ChkedInt: Integer read error - %s", what));
  if (*v < lo || *v > hi) raise(2651, strf("ChkedInt: %s out of range", what));
  return static_cast<int>(*v);
}

double HmmEditor::read_float(const char* what, double lo, double hi) {
  skip_space();
  const size_t start = pos_;
  while (pos_ < text_->size() && !std::isspace(static_cast<unsigned char>((*text_)[pos_]))) ++pos_;
  auto v = parse_double(text_->substr(start, pos_ - start));
  if (!v) raise(2650, strf("ChkedFloat: Float read error - %s", what));
  if (*v < lo || *v > hi) raise(2651, strf("ChkedFloat: %s out of range", what));
  return *v;
}

void HmmEditor::run_script(const std::string& text, const std::string& name) {
  text_ = &text;
  pos_ = 0;
  for (;;) {
    skip_space();
    if (pos_ + 2 > text.size()) break;
    const std::string cmd = text.substr(pos_, 2);
    pos_ += 2;
    if (pos_ < text.size() && !std::isspace(static_cast<unsigned char>(text[pos_])))
      raise(2650, strf("DoEdit: White space expected after command %s", cmd.c_str()));
    if (cmd == "AT") edit_trans(true);
    else if (cmd == "RT") edit_trans(false);
    else if (cmd == "MU") mix_up();
    else if (cmd == "TI") tie();
    else if (cmd == "UT") untie();
    else if (cmd == "CO") compact();
    else if (cmd == "SH") show();
    else if (cmd == "RN") hs_.opts.hmm_set_id = read_string("RN Rename the HMM Set identifier");
    else raise(2650, strf("DoEdit: Command %s not recognised (in %s)", cmd.c_str(), name.c_str()));
  }
  text_ = nullptr;
}

// AT/RT: HTK's EditTransMat, in single precision as HTK.
void HmmEditor::edit_trans(bool adding) {
  int max_states = 0;
  for (const HmmDef* h : hs_.physical_hmms()) max_states = std::max(max_states, h->num_states);
  const int i = read_int("From state", 1, max_states - 1);
  const int j = read_int("To state", 2, max_states);
  const float prob = adding ? static_cast<float>(read_float("AT transition prob", 0.0, 0.999999)) : 0.0f;
  if (rep_.tracing(T_BID)) {
    if (adding) rep_.printf("\nAT %d %d %.3f {}\n Adding transitions to transP\n", i, j, prob);
    else rep_.printf("\nRT %d %d {}\n Removing transitions from transP\n", i, j);
  }
  ItemList l = parse_item_list(*text_, pos_, hs_, 't');
  if (l.empty()) {
    rep_.warning(2631, "EditTransMat: No trans mats to edit!");
    return;
  }
  std::unordered_set<const TransMat*> seen;
  int nedit = 0;
  for (const Item& it : l.items) {
    TransMat& tm = *it.hmm->trans;
    if (!seen.insert(&tm).second) continue;
    const int N = it.hmm->num_states;
    if (i < 1 || i > N - 1 || j < 2 || j > N)
      raise(2632, strf("EditTransMat: States (%d->%d) out of range for %s", i, j,
                       it.hmm->name.c_str()));
    float* row = &tm.logp[(i - 1) * N];
    row[j - 1] = prob;
    float sum = 0.0f;
    for (int k = 1; k <= N; ++k)
      if (k != j) {
        const float x = row[k - 1];
        row[k - 1] = x < LSMALL ? 0.0f : static_cast<float>(std::exp(x));
        sum += row[k - 1];
      }
    sum /= 1.0f - row[j - 1];
    for (int k = 1; k <= N; ++k) {
      float x = row[k - 1];
      if (k != j) x /= sum;
      row[k - 1] = x < MINLARG ? static_cast<float>(LZERO) : static_cast<float>(std::log(x));
    }
    ++nedit;
  }
  if (rep_.tracing(T_BID)) rep_.printf(" %cT: %d transP matrices adjusted\n", adding ? 'A' : 'R', nedit);
}

// MU: HTK's MixUpCommand. A component is split into two with half its
// weight and means moved by +-0.2 standard deviations. The one split is
// the heaviest, counting weight minus the times it was split already, and
// components whose gConst is over 4 deviations below the set's mean are
// avoided.
void HmmEditor::mix_up() {
  skip_space();
  int trg;
  if (pos_ < text_->size() && (*text_)[pos_] == '+') {
    ++pos_;
    trg = -read_int("Mix increment", 1, 1 << 30);
  } else {
    trg = read_int("Mix target", 1, 1 << 30);
  }
  if (rep_.tracing(T_BID)) {
    if (trg > 0) rep_.printf("\nMU %d {}\n Mixup to %d components per stream\n", trg, trg);
    else rep_.printf("\nMU +%d {}\n Mixup by %d components per stream\n", -trg, -trg);
  }
  ItemList l = parse_item_list(*text_, pos_, hs_, 'p');
  if (l.empty()) {
    rep_.warning(2631, "MixUpCommand: No mixtures to increase!");
    return;
  }
  // gConst statistics over the distinct Gaussians (HTK's SetGCStats).
  fix_all_gconsts(hs_);
  double sum = 0, sumsq = 0;
  int count = 0;
  {
    std::unordered_set<const MixPdf*> seen;
    for (const HmmDef* h : hs_.physical_hmms())
      for (int i = 1; i + 1 < h->num_states; ++i)
        for (const StreamElem& se : h->states[i]->streams)
          for (const MixtureElem& me : se.mix)
            if (seen.insert(me.pdf.get()).second) {
              const float x = me.pdf->gconst;
              sum += x;
              sumsq += x * x;  // a float product, as in HTK
              ++count;
            }
  }
  const float mean_gc = static_cast<float>(sum / count);
  const float std_gc = static_cast<float>(std::sqrt(sumsq / count - mean_gc * mean_gc));
  if (rep_.tracing(T_IND)) rep_.printf("  Mean GC = %f, Std Dev GC = %f\n", mean_gc, std_gc);
  const float gthresh = static_cast<float>(mean_gc - 4.0 * std_gc);

  std::unordered_map<const MixPdf*, int> splits;  // HTK keeps this in the hook
  auto heaviest = [&](const std::string& hname, std::vector<MixtureElem>& me, int M) {
    int maxm = 0;
    float max = 0;
    for (int m = 0; m < M; ++m) {
      const MixPdf* mp = me[m].pdf.get();
      int& hook = splits[mp];
      float w = me[m].weight - hook;
      if (hook < 5000 && mp->gconst < gthresh) {
        w -= 5000.0f;
        hook = 5000;
        rep_.warning(2637, strf("HeaviestMix: mix %d in %s has v.small gConst [%f]", m + 1,
                                hname.c_str(), mp->gconst));
      }
      if (m == 0 || w > max) max = w, maxm = m;
    }
    if (me[maxm].weight <= MINMIX) raise(2697, "HeaviestMix:  heaviest mix is defunct!");
    if (rep_.tracing(T_DET))
      rep_.printf("               : Split %d (weight=%.3f, count=%d, score=%.3f)\n", maxm + 1,
                  me[maxm].weight, splits[me[maxm].pdf.get()], max);
    return maxm;
  };
  auto split = [&](const MixtureElem& mi, MixtureElem& m1, MixtureElem& m2) {
    const int count2 = splits[mi.pdf.get()] + 1;
    m1.pdf = clone_pdf(*mi.pdf);
    m2.pdf = clone_pdf(*mi.pdf);
    m1.weight = m2.weight = static_cast<float>(mi.weight / 2.0);
    splits[m1.pdf.get()] = splits[m2.pdf.get()] = count2;
    const int n = mi.pdf->mean->size();
    for (int k = 0; k < n; ++k) {
      const float x =
          static_cast<float>(std::sqrt(static_cast<double>(mi.pdf->var->v[k])) * static_cast<double>(0.2f));
      m1.pdf->mean->v[k] += x;
      m2.pdf->mean->v[k] -= x;
    }
  };

  std::unordered_set<const StreamElem*> done;
  int totm = 0, totM = 0;
  for (const Item& it : l.items) {
    StreamElem& ste = it.stream_elem();
    if (!done.insert(&ste).second) continue;
    const std::string& hname = it.hmm->name;
    const int M = ste.num_mix();
    for (const MixtureElem& me : ste.mix) splits[me.pdf.get()] = 0;
    for (const MixtureElem& me : ste.mix)
      if (me.pdf->ckind != CovKind::Diag && me.pdf->ckind != CovKind::InvDiag)
        raise(2640, "MixUpCommand: only diagonal covariances are supported");
    int defunct = 0;
    for (const MixtureElem& me : ste.mix) defunct += me.weight <= MINMIX ? 1 : 0;
    const int m = trg < 0 ? M - trg : trg;
    int n2fix = 0;
    if (m > M - defunct) {
      n2fix = std::min(m - M + defunct, defunct);
      for (int c = 0; c < n2fix; ++c) {  // HTK's FixDefunctMix
        int l2 = 0;
        while (l2 < M && !(ste.mix[l2].weight <= MINMIX)) ++l2;
        const int h = heaviest(hname, ste.mix, M);
        MixtureElem m1, m2;
        split(ste.mix[h], m1, m2);
        ste.mix[h] = m1;
        ste.mix[l2 < M ? l2 : M - 1] = m2;
      }
    }
    if (rep_.tracing(T_IND)) {
      if (n2fix > 0) rep_.printf("  %12s : mixup %d -> %d (%d defunct restored)\n", hname.c_str(), M, m, n2fix);
      else rep_.printf("  %12s : mixup %d -> %d\n", hname.c_str(), M, m);
    }
    if (m > M) {  // HTK's UpMix
      std::vector<MixtureElem> me(ste.mix);
      me.resize(m);
      for (int c = M; c < m; ++c) {
        const int h = heaviest(hname, me, c);
        MixtureElem m1, m2;
        split(me[h], m1, m2);
        me[h] = m1;
        me[c] = m2;
      }
      ste.mix = std::move(me);
    }
    totm += m;
    totM += M;
  }
  if (rep_.tracing(T_BID)) rep_.printf(" MU: Number of mixes increased from %d to %d\n", totM, totm);
}

// TI: HTK's TieCommand and its Tie* functions.
void HmmEditor::tie() {
  const std::string name = read_string("TI macro name");
  if (name.size() > 20) rep_.warning(2639, strf("TieCommand: %s is rather long for a macro name!", name.c_str()));
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (rep_.tracing(T_BID | T_MAC)) rep_.printf("\nTI %s {}\n Tie items\n", name.c_str());
  if (l.empty()) {
    rep_.warning(2631, strf("ApplyTie: Macro %s has nothing to tie of type %c", name.c_str(), l.type));
    return;
  }
  const Item& first = l.items.front();
  int use = 0;
  switch (l.type) {
    case 's': {
      // The typical state: largest sum of gConsts (defunct mixes -200).
      const Item* best = nullptr;
      double gmax = LZERO;
      for (const Item& it : l.items) {
        const StreamElem& se = it.state_info().streams[0];
        float gsum = 0;
        for (const MixtureElem& me : se.mix) gsum += me.weight > MINMIX ? me.pdf->gconst : -200.0f;
        if (gsum > gmax) gmax = gsum, best = &it;
      }
      if (!best) {
        rep_.warning(2638, strf("TypicalState: No typical state for %s", name.c_str()));
        best = &first;
      }
      StatePtr ts = best->hmm->states[best->state - 1];
      new_macro(hs_, 's', name, ts->macro).state = ts;
      for (const Item& it : l.items) it.hmm->states[it.state - 1] = ts;
      for (const HmmDef* h : hs_.physical_hmms())
        for (int i = 1; i + 1 < h->num_states; ++i) use += h->states[i] == ts ? 1 : 0;
      break;
    }
    case 't': {
      TransPtr t = first.hmm->trans;
      new_macro(hs_, 't', name, t->macro).trans = t;
      for (const Item& it : l.items) it.hmm->trans = t;
      for (const HmmDef* h : hs_.physical_hmms()) use += h->trans == t ? 1 : 0;
      break;
    }
    case 'm': {
      MixPdfPtr p = first.mix_elem().pdf;
      new_macro(hs_, 'm', name, p->macro).mix = p;
      use = 1;
      for (size_t k = 1; k < l.items.size(); ++k) {
        MixtureElem& me = l.items[k].mix_elem();
        if (me.pdf != p) me.pdf = p, ++use;
      }
      break;
    }
    case 'u': {
      VecPtr t = first.mix_elem().pdf->mean;
      new_macro(hs_, 'u', name, t->macro).vec = t;
      use = 1;
      for (size_t k = 1; k < l.items.size(); ++k) {
        MixPdf& mp = *l.items[k].mix_elem().pdf;
        if (mp.mean == t) continue;
        if (mp.mean->size() != t->size())
          raise(2630, strf("TieMean: Vector size mismatch %d vs %d", t->size(), mp.mean->size()));
        for (int i = 0; i < t->size(); ++i) t->v[i] += mp.mean->v[i];
        mp.mean = t;
        ++use;
      }
      for (float& x : t->v) x /= use;
      break;
    }
    case 'v': {
      VecPtr t = first.mix_elem().pdf->var;
      new_macro(hs_, 'v', name, t->macro).vec = t;
      use = 1;
      for (size_t k = 1; k < l.items.size(); ++k) {
        MixPdf& mp = *l.items[k].mix_elem().pdf;
        if (mp.var == t) continue;
        if (mp.var->size() != t->size())
          raise(2630, strf("TieVar: Vector size mismatch %d vs %d", t->size(), mp.var->size()));
        for (int i = 0; i < t->size(); ++i) t->v[i] = std::max(t->v[i], mp.var->v[i]);
        mp.var = t;
        ++use;
      }
      break;
    }
    default:
      raise(2640, strf("TieCommand: tying items of type %c is not supported", l.type));
  }
  if (rep_.tracing(T_DET | T_MAC))
    rep_.printf("   Macro: ~%c:%s created for %d/%d items\n", l.type, name.c_str(), use,
                static_cast<int>(l.items.size()));
}

// UT: HTK's Untie* functions: each item gets its own copy while others
// still use the macro; the last user keeps it, no longer as a macro.
void HmmEditor::untie() {
  if (rep_.tracing(T_BID | T_MAC)) rep_.print("\nUT {}\n Untie previously tied structures\n");
  ItemList l = parse_item_list(*text_, pos_, hs_, ' ');
  if (l.empty()) {
    rep_.warning(2631, "UntieCommand: No items to untie");
    return;
  }
  // Uses of each macro structure, counted as HTK counts them.
  std::unordered_map<const void*, int> uses;
  std::unordered_set<const StateInfo*> seen_s;
  std::unordered_set<const MixPdf*> seen_m;
  for (const HmmDef* h : hs_.physical_hmms()) {
    ++uses[h->trans.get()];
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo* si = h->states[i].get();
      ++uses[si];
      if (!seen_s.insert(si).second) continue;
      for (const StreamElem& se : si->streams)
        for (const MixtureElem& me : se.mix) {
          ++uses[me.pdf.get()];
          if (!seen_m.insert(me.pdf.get()).second) continue;
          ++uses[me.pdf->mean.get()];
          ++uses[me.pdf->var.get()];
        }
    }
  }
  auto step = [&](const void* obj, const std::string& macro, char t, auto&& do_clone,
                  std::string& macro_field) {
    if (macro.empty()) return;  // not a macro: HTK's use count is 0
    int& nu = uses[obj];
    if (nu == 1) forget_macro(hs_, t, macro_field);
    else if (nu > 1) do_clone(), --nu;
  };
  switch (l.type) {
    case 's':
      for (const Item& it : l.items) {
        StatePtr& sp = it.hmm->states[it.state - 1];
        StatePtr orig = sp;
        step(orig.get(), orig->macro, 's', [&] { sp = clone_state(*orig); }, orig->macro);
      }
      break;
    case 'm':
      for (const Item& it : l.items) {
        MixtureElem& me = it.mix_elem();
        MixPdfPtr orig = me.pdf;
        step(orig.get(), orig->macro, 'm', [&] { me.pdf = clone_pdf(*orig); }, orig->macro);
      }
      break;
    case 't':
      for (const Item& it : l.items) {
        TransPtr orig = it.hmm->trans;
        step(orig.get(), orig->macro, 't', [&] {
          it.hmm->trans = std::make_shared<TransMat>(*orig);
          it.hmm->trans->macro.clear();
        }, orig->macro);
      }
      break;
    case 'u':
    case 'v':
      for (const Item& it : l.items) {
        MixPdf& mp = *it.mix_elem().pdf;
        VecPtr& field = l.type == 'u' ? mp.mean : mp.var;
        VecPtr orig = field;
        step(orig.get(), orig->macro, l.type, [&] { field = clone_vec(orig); }, orig->macro);
      }
      break;
    case 'h':
      raise(2640, "UntieCommand: Joined HMMs cannot be untied");
    case 'p':
      raise(2640, "UntieCommand: Joined PDF's cannot be untied");
    default:
      raise(2640, strf("UntieCommand: Cannot untie %c's", l.type));
  }
  if (rep_.tracing(T_BID | T_MAC))
    rep_.printf(" UT: Untied %d ~%c structures\n", static_cast<int>(l.items.size()), l.type);
}

// CO: HTK's CompactCommand: models with the same transition matrix and
// states (or, when means and variances are macros, equivalent states)
// become one physical model; the new HMM list is written.
void HmmEditor::compact() {
  const std::string fn = read_string("CO hmmlist file name");
  if (rep_.tracing(T_BID)) rep_.printf("\nCO %s\n Create compact HMMList\n", fn.c_str());
  bool seen_mean = false, seen_var = false;
  for (const MacroEntry* m : hs_.table_order()) {
    if (m->type == 'm') seen_mean = seen_var = true;
    if (m->type == 'u') seen_mean = true;
    if (m->type == 'v' || m->type == 'i' || m->type == 'c' || m->type == 'x') seen_var = true;
  }
  const bool equiv_state = seen_mean && seen_var;
  auto equiv_states = [&](const StateInfo& a, const StateInfo& b) {
    if (a.streams.size() != b.streams.size()) return false;
    for (size_t s = 0; s < a.streams.size(); ++s) {
      const StreamElem &x = a.streams[s], &y = b.streams[s];
      if (x.num_mix() != y.num_mix()) return false;
      for (int m = 0; m < x.num_mix(); ++m) {
        if (x.num_mix() > 1 && x.mix[m].weight != y.mix[m].weight) return false;
        const MixPdf &p = *x.mix[m].pdf, &q = *y.mix[m].pdf;
        if (&p != &q && (p.mean != q.mean || p.var != q.var)) return false;
      }
    }
    return true;
  };
  auto equiv = [&](const HmmDef& a, const HmmDef& b) {
    if (a.num_states != b.num_states || a.trans != b.trans) return false;
    for (int i = 1; i + 1 < a.num_states; ++i) {
      const StateInfo *x = a.states[i].get(), *y = b.states[i].get();
      if (x != y && (!equiv_state || !equiv_states(*x, *y))) return false;
    }
    return true;
  };
  std::vector<HmmPtr> kept;
  std::unordered_map<const HmmDef*, HmmPtr> replaced;
  for (MacroEntry* m : hs_.table_order()) {
    if (m->type != 'h') continue;
    HmmPtr found;
    for (const HmmPtr& k : kept)
      if (equiv(*m->hmm, *k)) found = k;
    if (found) {
      if (rep_.tracing(T_DET)) rep_.printf("  %12s == %s\n", m->name.c_str(), found->name.c_str());
      replaced[m->hmm.get()] = found;
      hs_.delete_macro(*m);
    } else {
      if (rep_.tracing(T_DET)) rep_.printf("  %12s ++\n", m->name.c_str());
      kept.insert(kept.begin(), m->hmm);  // HTK searches its prepended list
    }
  }
  std::vector<std::pair<std::string, HmmPtr>> remap;
  for (MacroEntry* m : hs_.table_order())
    if (m->type == 'l') {
      auto it = replaced.find(m->hmm.get());
      if (it != replaced.end()) {
        remap.emplace_back(m->name, it->second);
        hs_.delete_macro(*m);
      }
    }
  for (auto& [lname, target] : remap) {
    hs_.add_macro('l', lname, 0).hmm = target;
    ++target->nuse;
  }
  save_hmm_list(hs_, fn);
  if (rep_.tracing(T_BID))
    rep_.printf(" CO: HMMs %d Logical %d Physical\n", hs_.num_logical(), hs_.num_physical());
}

// SH: HTK's ShowHMMSet (its ShowWhere remembers the last place printed,
// across models and commands).
void HmmEditor::show() {
  rep_.print("Summary of Current HMM Set\n");
  auto where = [&](int j, int s, int m) {
    if (j != show_state_) {
      rep_.printf("\n  State %d: ", j);
      show_stream_ = show_mix_ = -1;
      show_state_ = j;
    }
    if (s != show_stream_ && s != -1) {
      rep_.printf("\n    Stream %d: ", s);
      show_mix_ = -1;
      show_stream_ = s;
    }
    if (m != show_mix_ && m != -1) {
      rep_.printf("\n      Mix %d: ", m);
      show_mix_ = m;
    }
  };
  int n = 0;
  for (MacroEntry* e : hs_.table_order()) {
    if (e->type != 'h') continue;
    const HmmDef& h = *e->hmm;
    rep_.printf("\n%d.Name: %s", ++n, e->name.c_str());
    if (!h.trans->macro.empty()) rep_.printf("\n   TransP:  ~t:%s", h.trans->macro.c_str());
    for (int i = 2; i < h.num_states; ++i) {
      const StateInfo& si = *h.states[i - 1];
      if (!si.macro.empty()) where(i, -1, -1), rep_.printf(" ~s:%s", si.macro.c_str());
      for (size_t s = 0; s < si.streams.size(); ++s)
        for (int m = 0; m < si.streams[s].num_mix(); ++m) {
          const MixtureElem& me = si.streams[s].mix[m];
          if (!(me.weight > MINMIX)) continue;
          const int ss = static_cast<int>(s + 1);
          if (!me.pdf->macro.empty()) where(i, ss, m + 1), rep_.printf(" ~m:%s", me.pdf->macro.c_str());
          if (!me.pdf->mean->macro.empty())
            where(i, ss, m + 1), rep_.printf(" ~u:%s", me.pdf->mean->macro.c_str());
          if (me.pdf->var && !me.pdf->var->macro.empty())
            where(i, ss, m + 1), rep_.printf(" ~v:%s", me.pdf->var->macro.c_str());
        }
    }
  }
  rep_.print("\n------------\n");
  rep_.flush();
}

// HTK's PurgeMacros: macros no model uses any more are dropped (variance
// floors are kept).
void HmmEditor::purge_macros() {
  std::unordered_set<const void*> used;
  for (const HmmDef* h : hs_.physical_hmms()) {
    used.insert(h->trans.get());
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo* si = h->states[i].get();
      used.insert(si);
      if (si->weights) used.insert(si->weights.get());
      if (si->dur) used.insert(si->dur.get());
      for (const StreamElem& se : si->streams)
        for (const MixtureElem& me : se.mix) {
          used.insert(me.pdf.get());
          used.insert(me.pdf->mean.get());
          if (me.pdf->var) used.insert(me.pdf->var.get());
          if (me.pdf->inv) used.insert(me.pdf->inv.get());
        }
    }
  }
  for (MacroEntry* m : hs_.table_order()) {
    const void* obj = nullptr;
    switch (m->type) {
      case 's': obj = m->state.get(); break;
      case 'm': obj = m->mix.get(); break;
      case 't': obj = m->trans.get(); break;
      case 'i': case 'c': obj = m->tri.get(); break;
      case 'u': case 'w': case 'd': obj = m->vec.get(); break;
      case 'v':
        if (starts_with(m->name, "varFloor")) continue;
        obj = m->vec.get();
        break;
      default: continue;
    }
    if (!used.count(obj)) hs_.delete_macro(*m);
  }
}

void HmmEditor::finish() {
  fix_all_gconsts(hs_);
  purge_macros();
}

}  // namespace ghtk
