#include "hmmdefs/edit/duplicate.h"

#include <cctype>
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

// HTK's Dup* functions: a macro structure maps to its replacement (itself
// when its type is not duplicated, its copy once made), anything else is
// copied.
class Duplicator {
 public:
  Duplicator(HmmSet& hs, const std::string& types) : hs_(hs), types_(types) { count_uses(); }

  bool duplicated(char t) const { return types_.find(t) != std::string::npos; }

  // The replacement of a macro structure (HTK's SetMacroHook).
  void keep(const MacroEntry& m) {
    switch (m.type) {
      case 's': states_[m.state.get()] = m.state; break;
      case 'm': pdfs_[m.mix.get()] = m.mix; break;
      case 'u': case 'v': case 'w': case 'd': vecs_[m.vec.get()] = m.vec; break;
      case 'i': case 'c': tris_[m.tri.get()] = m.tri; break;
      case 't': trans_[m.trans.get()] = m.trans; break;
      default: break;
    }
  }

  // HTK's DupMacro: the copy of macro m, named `name`.
  void dup_macro(const MacroEntry& m, const std::string& name, int fidx) {
    MacroEntry body;
    switch (m.type) {
      case 's': body.state = dup_state(m.state, true); states_[m.state.get()] = body.state; break;
      case 'm': body.mix = dup_pdf(m.mix, true); pdfs_[m.mix.get()] = body.mix; break;
      case 'u': case 'v': case 'w': case 'd': body.vec = dup_vec(m.vec); vecs_[m.vec.get()] = body.vec; break;
      case 'i': case 'c': body.tri = dup(m.tri, tris_, "DupSTriMat: could not find replacement TriMat macro"); tris_[m.tri.get()] = body.tri; break;
      case 't': body.trans = dup(m.trans, trans_, "DupSMatrix: could not find replacement matrix macro"); trans_[m.trans.get()] = body.trans; break;
      default: return;
    }
    hs_.define_macro(m.type, name, fidx, body);
  }

  HmmPtr dup_hmm(const HmmDef& src, const std::string& name) {
    auto t = std::make_shared<HmmDef>();
    t->name = name;
    t->num_states = src.num_states;
    t->dur = dup_vec(src.dur);
    t->trans = dup(src.trans, trans_, "DupSMatrix: could not find replacement matrix macro");
    t->states.assign(src.states.size(), nullptr);
    for (size_t i = 0; i < src.states.size(); ++i)
      if (src.states[i]) t->states[i] = dup_state(src.states[i], false);
    return t;
  }

 private:
  // HTK's use counts: macros referenced by the models (others have none).
  void count_uses() {
    for (const HmmDef* h : hs_.physical_hmms()) {
      used_.insert(h->trans.get());
      used_.insert(h->dur.get());
      for (const StatePtr& si : h->states) {
        if (!si) continue;
        used_.insert(si.get());
        used_.insert(si->weights.get());
        used_.insert(si->dur.get());
        for (const StreamElem& se : si->streams)
          for (const MixtureElem& me : se.mix) {
            used_.insert(me.pdf.get());
            used_.insert(me.pdf->mean.get());
            used_.insert(me.pdf->var.get());
            used_.insert(me.pdf->inv.get());
          }
      }
    }
  }

  // The replacement recorded for a macro structure (HTK's hook).
  template <class T>
  static std::shared_ptr<T> replacement(const std::unordered_map<const T*, std::shared_ptr<T>>& hooks,
                                        const T* p, const char* missing) {
    auto it = hooks.find(p);
    if (it == hooks.end()) raise(2692, missing);
    return it->second;
  }

  template <class T>
  std::shared_ptr<T> dup(const std::shared_ptr<T>& p, std::unordered_map<const T*, std::shared_ptr<T>>& hooks,
                         const char* missing) {
    if (!p) return nullptr;
    if (!p->macro.empty() && used_.count(p.get())) return replacement(hooks, p.get(), missing);
    auto c = std::make_shared<T>(*p);
    c->macro.clear();
    return c;
  }
  VecPtr dup_vec(const VecPtr& v) { return dup(v, vecs_, "DupSVector: could not find replacement vector macro"); }

  MixPdfPtr dup_pdf(const MixPdfPtr& s, bool force) {
    if (!s->macro.empty() && !force)
      return replacement(pdfs_, s.get(), "DupMixPDF: could not find dup mixpdf macro");
    auto t = std::make_shared<MixPdf>(*s);
    t->macro.clear();
    t->mean = dup_vec(s->mean);
    t->var = dup_vec(s->var);
    t->inv = dup(s->inv, tris_, "DupSTriMat: could not find replacement TriMat macro");
    return t;
  }

  StatePtr dup_state(const StatePtr& si, bool force) {
    if (!si->macro.empty() && !force)
      return replacement(states_, si.get(), "DupState: could not find dup stateInfo macro");
    auto t = std::make_shared<StateInfo>(*si);
    t->macro.clear();
    for (StreamElem& se : t->streams)
      for (MixtureElem& me : se.mix)
        if (me.weight > MINMIX) me.pdf = dup_pdf(me.pdf, false);
    t->dur = dup_vec(si->dur);
    t->weights = dup_vec(si->weights);
    return t;
  }

  HmmSet& hs_;
  std::string types_;
  std::unordered_set<const void*> used_;
  std::unordered_map<const StateInfo*, StatePtr> states_;
  std::unordered_map<const MixPdf*, MixPdfPtr> pdfs_;
  std::unordered_map<const ParamVec*, VecPtr> vecs_;
  std::unordered_map<const TriMat*, TriMatPtr> tris_;
  std::unordered_map<const TransMat*, TransPtr> trans_;
};

// The copy's name: the id before the right context, else at the end.
std::string dup_name(const std::string& name, const std::string& id) {
  const size_t plus = name.find('+');
  if (plus == std::string::npos) return name + id;
  return name.substr(0, plus) + id + "+" + name.substr(plus + 1);
}

}  // namespace

DupCounts duplicate_set(HmmSet& hs, const std::vector<MacroEntry*>& table, const std::string& types,
                        const std::string& id, Reporter& rep) {  Duplicator d(hs, types);
  auto dup_trace = [&](const MacroEntry& m, const std::string& name) {
    if (rep.tracing(T_DET | T_MAC))
      rep.printf("   Dup Macro: ~%c:%-20s (from %s)\n", m.type, name.c_str(), m.name.c_str());
  };
  for (MacroEntry* m : table) {
    if (m->type == 'l' || m->type == 'h') continue;
    if (!d.duplicated(m->type)) d.keep(*m);
    if (m->type == 'm' || m->type == 's' || !d.duplicated(m->type)) continue;
    dup_trace(*m, m->name + id);
    d.dup_macro(*m, m->name + id, hs.edit_fidx);
  }
  for (char t : {'m', 's'}) {
    if (!d.duplicated(t)) continue;
    for (MacroEntry* m : table)
      if (m->type == t) {
        dup_trace(*m, m->name + id);
        d.dup_macro(*m, m->name + id, hs.edit_fidx);
      }
  }
  DupCounts n;
  std::unordered_map<const HmmDef*, HmmPtr> copies;
  for (MacroEntry* m : table) {
    if (m->type != 'l' && m->type != 'h') continue;
    const std::string name = dup_name(m->name, id);
    HmmPtr& c = copies[m->hmm.get()];
    if (!c) c = d.dup_hmm(*m->hmm, name);
    if (m->type == 'h') {
      c->name = name;
      hs.add_macro('h', name, hs.edit_fidx).hmm = c;
      ++n.physical;
    } else {
      hs.add_logical(name, c, hs.edit_fidx);
      ++n.logical;
    }
    if (rep.tracing(T_DET)) rep.printf("   Dup Model: %s\n", name.c_str());
  }
  return n;
}

}  // namespace ghtk
