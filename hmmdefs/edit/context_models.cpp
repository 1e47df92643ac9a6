#include "hmmdefs/edit/context_models.h"

#include "hmmdefs/model/clone.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

std::string base_phone(const std::string& name) {
  const size_t minus = name.find('-');
  std::string b = minus == std::string::npos ? name : name.substr(minus + 1);
  const size_t plus = b.rfind('+');
  return plus == std::string::npos ? b : b.substr(0, plus);
}

namespace {

// HTK's FindBaseModel for the model named `base` (name with contexts
// stripped as the caller needs).
HmmDef& find_base(HmmSet& hs, const std::string& base, const std::string& name,
                  const std::vector<HmmListEntry>& list) {
  HmmDef* h = hs.find_logical(base);
  if (h) return *h;
  // HTK knows the names it has read (of macros, models and lists) and
  // tells a name never seen from one that is not a model.
  bool known = false;
  for (const char* t = "hlstmuvicwdx"; *t && !known; ++t) known = hs.find_macro(*t, base) != nullptr;
  for (const HmmListEntry& e : list) known = known || e.logical == base || e.physical == base;
  if (!known) raise(2635, strf("FindBaseModel: No Base Model %s for %s", base.c_str(), name.c_str()));
  raise(2635, strf("FindBaseModel: Cannot Find HMM %s in Current List", base.c_str()));
}

}  // namespace

HmmDef& base_model(HmmSet& hs, const std::string& name, const std::vector<HmmListEntry>& list) {
  return find_base(hs, base_phone(name), name, list);
}

TriphoneCounts make_triphones(HmmSet& hs, const std::vector<HmmListEntry>& list) {
  HmmSet target;
  for (const HmmListEntry& e : list) target.add_hmm(e.logical, e.physical);
  TriphoneCounts n;
  std::vector<std::pair<std::pair<const HmmDef*, const HmmDef*>, HmmPtr>> made;
  for (MacroEntry* m : target.table_order()) {
    if (m->type != 'l') continue;
    const std::string& s = m->name;
    const size_t minus = s.find('-');
    if (minus == std::string::npos || s.rfind('+') == std::string::npos) {
      clone_hmm_shared(find_base(hs, s, s, list), *m->hmm);
      m->hmm->nuse = 0;
      ++n.others;
      continue;
    }
    HmmDef& right = find_base(hs, s.substr(minus + 1), s, list);
    const std::string no_right = s.substr(0, s.rfind('+'));
    HmmDef& left = find_base(hs, no_right, s, list);
    HmmPtr same;
    for (auto& [pair, hmm] : made)
      if (pair.first == &left && pair.second == &right) same = hmm;
    if (same) {
      m->hmm = same;  // HTK points the logical name at the model made first
      ++same->nuse;
      continue;
    }
    made.push_back({{&left, &right}, m->hmm});
    clone_hmm_shared(right, *m->hmm);
    m->hmm->nuse = 0;  // HTK's CloneHMM: so its PurgeMacros drops the model
    ++n.triphones;
    m->hmm->states[1] = clone_state_shared(left.states[1]);
  }
  hs.swap_models(target);
  return n;
}

void clone_to_list(HmmSet& hs, const std::vector<HmmListEntry>& list) {
  HmmSet target;
  for (const HmmListEntry& e : list) target.add_hmm(e.logical, e.physical);
  for (const MacroEntry* m : target.table_order()) {
    if (m->type != 'l') continue;
    HmmDef* old = hs.find_logical(m->name);
    clone_hmm_shared(old ? *old : base_model(hs, m->name, list), *m->hmm);
  }
  hs.swap_models(target);
}

}  // namespace ghtk
