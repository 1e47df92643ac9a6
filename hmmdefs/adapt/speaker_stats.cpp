#include "hmmdefs/adapt/speaker_stats.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

SpeakerStats::ClassOuter make_outer(const std::vector<int>& blocks, int dim) {
  SpeakerStats::ClassOuter o;
  o.inv_var_occ.assign(dim, 0.0);
  o.last_obs.assign(dim, 0.0f);
  int start = 0;
  for (int b : blocks) {
    for (int i = 0; i < b; ++i) {
      o.block_of_dim.push_back(b);
      o.block_start.push_back(start);
      o.tri.emplace_back(static_cast<size_t>(b) * (b + 1) / 2, 0.0f);
    }
    start += b;
  }
  return o;
}

}  // namespace

SpeakerStats::SpeakerStats(const BaseClass& bc, XFormKind kind,
                           const std::vector<std::vector<int>>& blocks) {
  by_class_.resize(bc.num_classes());
  for (int c = 0; c < bc.num_classes(); ++c)
    for (const ClassComponent& k : bc.classes[c]) {
      if (!k.pdf->var)  // HTK's transforms need diagonal covariances
        raise(999, strf("AccMixPDFStats: bad ckind %d", static_cast<int>(k.pdf->ckind)));
      index_[k.pdf] = static_cast<int>(comps_.size());
      by_class_[c].push_back(static_cast<int>(comps_.size()));
      comps_.push_back({k.pdf, c, 0.0f, std::vector<float>(k.pdf->size(), 0.0f)});
    }
  if (kind == XFormKind::Cmllr || kind == XFormKind::MllrCov)
    for (int c = 0; c < bc.num_classes(); ++c)
      outer_.push_back(
          make_outer(blocks[c], bc.classes[c].empty() ? 0 : bc.classes[c][0].pdf->size()));
}

int SpeakerStats::component_of(const MixPdf* pdf) const {
  auto it = index_.find(pdf);
  return it == index_.end() ? -1 : it->second;
}

void SpeakerStats::add(int comp, int t, double lr, const float* obs) {
  Component& c = comps_[comp];
  c.occ += lr;  // float accumulators, as HTK's RegAcc
  for (size_t i = 0; i < c.sum.size(); ++i) c.sum[i] += lr * obs[i];
  if (outer_.empty()) return;
  if (t != frame_) {
    close_frame();
    for (ClassOuter& o : outer_) o.last_obs.assign(obs, obs + o.last_obs.size());
    frame_ = t;
  }
  ClassOuter& o = outer_[c.cls];
  for (size_t i = 0; i < o.inv_var_occ.size(); ++i)
    o.inv_var_occ[i] += inv_var(*c.pdf, static_cast<int>(i)) * lr;
}

// The finished frame's outer products, each row's weighted by its
// dimension's inverse-variance occupation (HTK's UpdateBaseAccs).
void SpeakerStats::close_frame() {
  for (ClassOuter& o : outer_) {
    if (o.inv_var_occ.empty() || !(o.inv_var_occ[0] > 0)) continue;
    for (size_t i = 0; i < o.tri.size(); ++i) {
      const int b = o.block_of_dim[i], s = o.block_start[i];
      std::vector<float>& tm = o.tri[i];
      for (int j = 0, p = 0; j < b; ++j)
        for (int k = 0; k <= j; ++k, ++p) {
          const float m = o.last_obs[s + j] * o.last_obs[s + k];
          tm[p] += m * o.inv_var_occ[i];
        }
    }
    o.inv_var_occ.assign(o.inv_var_occ.size(), 0.0);
  }
}

void SpeakerStats::flush() {
  close_frame();
  frame_ = -1;
}

void SpeakerStats::clear() {
  for (Component& c : comps_) {
    c.occ = 0.0f;
    c.sum.assign(c.sum.size(), 0.0f);
  }
  for (ClassOuter& o : outer_) {
    for (auto& tm : o.tri) tm.assign(tm.size(), 0.0f);
    o.inv_var_occ.assign(o.inv_var_occ.size(), 0.0);
  }
  frame_ = -1;
}

}  // namespace ghtk
