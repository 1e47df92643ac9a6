#include "hmmdefs/train/global_stats.h"

#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

void GlobalStats::add(const float* x) {
  ++n_;
  float* sq = sq_.data();
  for (int i = 0; i < dim_; ++i) {
    const float v = x[i];
    sum_[i] += v;
    if (!full_) {
      sq[i] += v * v;
    } else {
      for (int j = 0; j < i; ++j) sq[i * (i + 1) / 2 + j] += v * x[j];
      sq[i * (i + 1) / 2 + i] += v * v;
    }
  }
}

void GlobalStats::finish(float min_var, std::vector<float>& mean, std::vector<float>& cov) const {
  if (n_ < 2) raise(2021, strf("CalcCovs: Only %ld speech frames accumulated", n_));
  const float n = float(n_);
  mean.resize(dim_);
  cov.resize(sq_.size());
  for (int i = 0; i < dim_; ++i) mean[i] = sum_[i] / n;
  for (int i = 0; i < dim_; ++i) {
    if (!full_) {
      const float v = sq_[i] / n - mean[i] * mean[i];
      cov[i] = v > min_var ? v : min_var;
      continue;
    }
    for (int j = 0; j <= i; ++j) {
      const float v = sq_[i * (i + 1) / 2 + j] / n - mean[i] * mean[j];
      cov[i * (i + 1) / 2 + j] = (i != j || v > min_var) ? v : min_var;
    }
  }
}

std::string format_var_floors(const std::vector<float>& var, const std::vector<int>& swidth,
                              float scale) {
  std::string out;
  size_t k = 0;
  for (size_t s = 0; s < swidth.size(); ++s) {
    out += strf("~v varFloor%d\n<Variance> %d\n", int(s + 1), swidth[s]);
    for (int i = 0; i < swidth[s]; ++i, ++k) out += strf(" %e", double(var[k] * scale));
    out += "\n";
  }
  return out;
}

StreamStats::StreamStats(const HmmSet& hs, const HmmDef& hmm)
    : swidth_(hs.opts.swidth), offset_(stream_offsets(swidth_)) {
  for (size_t s = 0; s < swidth_.size(); ++s) {
    bool full = false;
    for (int j = 1; j + 1 < hmm.num_states; ++j)
      for (const MixtureElem& me : hmm.state(j).streams[s].mix)
        full = full || me.pdf->ckind == CovKind::Full;
    stats_.emplace_back(swidth_[s], full);
  }
}

void StreamStats::add(const float* frame) {
  for (size_t s = 0; s < stats_.size(); ++s) stats_[s].add(frame + offset_[s]);
}

std::vector<float> StreamStats::apply(HmmDef& hmm, bool update_means, float min_var) const {
  const int S = int(swidth_.size());
  std::vector<std::vector<float>> mean(S), cov(S), inv(S);
  std::vector<float> floor_base;
  for (int s = 0; s < S; ++s) {
    stats_[s].finish(min_var, mean[s], cov[s]);
    if (stats_[s].full()) {
      TriMat t;
      t.n = swidth_[s];
      t.v = cov[s];
      cov_invert(t);
      inv[s] = t.v;
      for (int k = 0; k < swidth_[s]; ++k) floor_base.push_back(cov[s][k * (k + 1) / 2 + k]);
    } else {
      floor_base.insert(floor_base.end(), cov[s].begin(), cov[s].end());
    }
  }
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (int s = 0; s < S; ++s)
      for (MixtureElem& me : hmm.state(j).streams[s].mix) {
        MixPdf& mp = *me.pdf;
        if (update_means) mp.mean->v = mean[s];
        if (mp.ckind == CovKind::Full) {
          mp.inv->v = inv[s];
        } else if (stats_[s].full()) {
          // HTK copies the diagonal of the inverse here.
          for (int k = 0; k < swidth_[s]; ++k) mp.var->v[k] = inv[s][k * (k + 1) / 2 + k];
        } else {
          mp.var->v = cov[s];
        }
      }
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (StreamElem& se : hmm.state(j).streams)
      for (MixtureElem& me : se.mix)
        if (me.weight > MINMIX) fix_mix_gconst(*me.pdf);
  return floor_base;
}

}  // namespace ghtk
