#include "hmmdefs/edit/full_covariance.h"

#include <unordered_map>

#include "htkio/base/error.h"

namespace ghtk {

void to_full_covariance(HmmSet& hs) {
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(2640, "FullCovarCommand: Only possible for continuous models");
  if (hs.opts.cov_kind != CovKind::Diag)
    raise(2640, "FullCovarCommand: Only implemented for DIAGC models");
  std::unordered_map<const ParamVec*, TriMatPtr> done;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (StreamElem& se : h->states[i]->streams)
        for (MixtureElem& me : se.mix) {
          MixPdf& mp = *me.pdf;
          if (mp.ckind != CovKind::Diag) continue;
          auto it = done.find(mp.var.get());
          if (it == done.end()) {
            auto inv = std::make_shared<TriMat>();
            inv->n = mp.var->size();
            inv->v.assign(static_cast<size_t>(inv->n) * (inv->n + 1) / 2, 0.0f);
            for (int k = 0; k < inv->n; ++k) {
              float v = mp.var->v[k];
              if (v > 1e30f) v = 1e30f;
              if (v < 1e-30f) v = 1e-30f;
              inv->at(k, k) = 1 / v;
            }
            if (!mp.var->macro.empty()) {
              MacroEntry* m = hs.find_macro('v', mp.var->macro);
              inv->macro = mp.var->macro;
              hs.delete_macro(*m);
              hs.add_macro('i', inv->macro, hs.edit_fidx).tri = inv;
            }
            it = done.emplace(mp.var.get(), inv).first;
          }
          mp.ckind = CovKind::Full;
          mp.inv = it->second;
          mp.var.reset();
        }
  hs.opts.cov_kind = CovKind::Full;
}

}  // namespace ghtk
