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

namespace {

template <class T>
std::shared_ptr<T> share_or_copy(const std::shared_ptr<T>& p) {
  if (!p || !p->macro.empty()) return p;
  return std::make_shared<T>(*p);
}

MixPdfPtr share_or_copy_pdf(const MixPdfPtr& p) {
  if (!p || !p->macro.empty()) return p;
  auto c = std::make_shared<MixPdf>(*p);
  c->mean = share_or_copy(p->mean);
  c->var = share_or_copy(p->var);
  c->inv = share_or_copy(p->inv);
  return c;
}

StatePtr share_or_copy_state(const StatePtr& s) {
  if (!s || !s->macro.empty()) return s;
  auto c = std::make_shared<StateInfo>(*s);
  for (StreamElem& se : c->streams)
    for (MixtureElem& me : se.mix) me.pdf = share_or_copy_pdf(me.pdf);
  c->weights = share_or_copy(s->weights);
  c->dur = share_or_copy(s->dur);
  return c;
}

}  // namespace

StatePtr clone_state_shared(const StatePtr& s) { return share_or_copy_state(s); }

void clone_hmm_shared(const HmmDef& src, HmmDef& tgt) {
  tgt.num_states = src.num_states;
  tgt.dur = share_or_copy(src.dur);
  tgt.trans = share_or_copy(src.trans);
  tgt.states.assign(src.states.size(), nullptr);
  for (size_t i = 0; i < src.states.size(); ++i) tgt.states[i] = share_or_copy_state(src.states[i]);
}

}  // namespace ghtk
