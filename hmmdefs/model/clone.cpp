#include "hmmdefs/model/clone.h"

#include <memory>

namespace ghtk {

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

}  // namespace ghtk
