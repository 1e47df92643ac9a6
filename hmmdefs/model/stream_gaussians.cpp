#include "hmmdefs/model/stream_gaussians.h"

#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

StreamGaussians::StreamGaussians(const std::vector<int>& swidth,
                                 const std::vector<std::pair<int, const MixPdf*>>& gaussians,
                                 int blocks_per_group) {
  const int S = static_cast<int>(swidth.size());
  offset_.assign(S, 0);
  for (int s = 1; s < S; ++s) offset_[s] = offset_[s - 1] + swidth[s - 1];
  where_.resize(gaussians.size());
  std::vector<std::vector<int>> diag(S);  // per stream: its diagonal Gaussians
  for (size_t g = 0; g < gaussians.size(); ++g) {
    const auto& [s, mp] = gaussians[g];
    Where& w = where_[g];
    w.stream = s;
    if (mp->ckind == CovKind::Full) {
      w.full = true;
      w.group = static_cast<int>(full_.size());
      full_.push_back(mp);
    } else if (mp->ckind == CovKind::Diag) {
      diag[s].push_back(static_cast<int>(g));
    } else {
      raise(7399, strf("StreamGaussians: covariance kind %s is not supported",
                       cov_kind_name(mp->ckind)));
    }
  }
  for (int s = 0; s < S; ++s) {
    blocks_.emplace_back(static_cast<int>(diag[s].size()), swidth[s], blocks_per_group);
    GaussBlocks& gb = blocks_.back();
    group_size_ = gb.group_size();
    const int base = static_cast<int>(groups_.size());
    for (int k = 0; k < gb.num_groups(); ++k) groups_.push_back({s, k});
    for (size_t i = 0; i < diag[s].size(); ++i) {
      const int g = diag[s][i];
      const MixPdf& mp = *gaussians[g].second;
      gb.set(static_cast<int>(i), mp.mean->v.data(), mp.var->v.data(), mp.gconst);
      where_[g].group = base + static_cast<int>(i) / group_size_;
      where_[g].lane = static_cast<int>(i) % group_size_;
    }
  }
}

StreamGaussians::Cache StreamGaussians::make_cache() const {
  Cache c;
  c.value.assign(groups_.size() * group_size_ + full_.size(), 0.0f);
  c.block_stamp.assign(groups_.size(), -1);
  c.full_stamp.assign(full_.size(), -1);
  return c;
}

float StreamGaussians::full_log_prob(const Where& w, const float* frame, long stamp,
                                     Cache& c) const {
  float& v = c.value[groups_.size() * group_size_ + w.group];
  if (c.full_stamp[w.group] != stamp) {
    c.full_stamp[w.group] = stamp;
    v = static_cast<float>(gaussian_log_prob(*full_[w.group], frame + offset_[w.stream]));
  }
  return v;
}

}  // namespace ghtk
