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

HmmDef& base_model(HmmSet& hs, const std::string& name, const std::vector<HmmListEntry>& list) {
  const std::string base = base_phone(name);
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
