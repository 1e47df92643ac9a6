#include "lattice/decoder/model_catalog.h"

namespace ghtk {

namespace {

std::vector<std::string> label_order(const HmmSet& hs, const Dictionary& dict) {
  std::vector<std::string> order;
  for (const std::string& l : hs.logical_names()) {
    order.push_back(l);
    if (const HmmDef* h = hs.find_logical(l)) order.push_back(h->name);
  }
  for (const std::string& w : dict.words()) {
    order.push_back(w);
    for (const Pronunciation& p : *dict.find(w)) {
      if (p.has_outsym && !p.outsym.empty()) order.push_back(p.outsym);
      order.insert(order.end(), p.units.begin(), p.units.end());
    }
  }
  return order;
}

}  // namespace

ModelCatalog model_catalog(const HmmSet& hs, const DecoderModels& models, const Dictionary& dict) {
  const DecoderModels* m = &models;
  ModelLookup lookup = [m](const std::string& unit, int* hmm, bool* tee) {
    const int i = m->find(unit);
    if (i < 0) return false;
    *hmm = i;
    *tee = m->hmm(i).tee;
    return true;
  };
  return ModelCatalog{lookup, hs.logical_names(), label_order(hs, dict)};
}

}  // namespace ghtk
