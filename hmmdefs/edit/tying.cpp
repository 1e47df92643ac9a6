#include "hmmdefs/edit/tying.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/model/clone.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

// Gives `name` (type t) to the structure in e's pointer fields.
MacroEntry& new_macro(HmmSet& hs, char t, const std::string& name, std::string& macro_field) {
  if (!macro_field.empty())
    if (MacroEntry* old = hs.find_macro(t, macro_field)) hs.delete_macro(*old);
  MacroEntry& e = hs.add_macro(t, name, hs.edit_fidx);
  macro_field = name;
  return e;
}

void forget_macro(HmmSet& hs, char t, std::string& macro_field) {
  if (macro_field.empty()) return;
  if (MacroEntry* m = hs.find_macro(t, macro_field)) hs.delete_macro(*m);
  macro_field.clear();
}

}  // namespace

void tie_items(HmmSet& hs, const ItemList& l, const std::string& name, Reporter& rep) {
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
        rep.warning(2638, strf("TypicalState: No typical state for %s", name.c_str()));
        best = &first;
      }
      StatePtr ts = best->hmm->states[best->state - 1];
      new_macro(hs, 's', name, ts->macro).state = ts;
      for (const Item& it : l.items) it.hmm->states[it.state - 1] = ts;
      for (const HmmDef* h : hs.physical_hmms())
        for (int i = 1; i + 1 < h->num_states; ++i) use += h->states[i] == ts ? 1 : 0;
      break;
    }
    case 't': {
      TransPtr t = first.hmm->trans;
      new_macro(hs, 't', name, t->macro).trans = t;
      for (const Item& it : l.items) it.hmm->trans = t;
      for (const HmmDef* h : hs.physical_hmms()) use += h->trans == t ? 1 : 0;
      break;
    }
    case 'm': {
      MixPdfPtr p = first.mix_elem().pdf;
      new_macro(hs, 'm', name, p->macro).mix = p;
      use = 1;
      for (size_t k = 1; k < l.items.size(); ++k) {
        MixtureElem& me = l.items[k].mix_elem();
        if (me.pdf != p) me.pdf = p, ++use;
      }
      break;
    }
    case 'u': {
      VecPtr t = first.mix_elem().pdf->mean;
      new_macro(hs, 'u', name, t->macro).vec = t;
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
      new_macro(hs, 'v', name, t->macro).vec = t;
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
  if (rep.tracing(T_DET | T_MAC))
    rep.printf("   Macro: ~%c:%s created for %d/%d items\n", l.type, name.c_str(), use,
                static_cast<int>(l.items.size()));
}

void untie_items(HmmSet& hs, const ItemList& l, Reporter& rep) {
  // Uses of each macro structure, counted as HTK counts them.
  std::unordered_map<const void*, int> uses;
  std::unordered_set<const StateInfo*> seen_s;
  std::unordered_set<const MixPdf*> seen_m;
  for (const HmmDef* h : hs.physical_hmms()) {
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
    if (nu == 1) forget_macro(hs, t, macro_field);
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
  if (rep.tracing(T_BID | T_MAC))
    rep.printf(" UT: Untied %d ~%c structures\n", static_cast<int>(l.items.size()), l.type);
}

}  // namespace ghtk
