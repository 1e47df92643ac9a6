#include "hmmdefs/train/segmental_kmeans.h"

#include <cmath>
#include <unordered_map>

#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/train/segment_outp.h"
#include "hmmdefs/train/viterbi_segment.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

class SegmentalKMeans {
 public:
  SegmentalKMeans(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs, const SegmentalKMeansOptions& o,
                 Reporter& rep)
      : hs_(hs), hmm_(hmm), segs_(segs), o_(o), rep_(rep), N_(hmm.num_states),
        swidth_(hs.opts.swidth), offsets_(stream_offsets(swidth_)),
        floors_(variance_floors(hs, o.min_var)), var_uses_(variance_uses(hs)),
        acc_(hmm, swidth_) {}

  void run() {
    if (rep_.tracing(1)) rep_.print("Starting Estimation Process\n");
    if (o_.uniform) uniform_segmentation();
    ViterbiAligner aligner(hmm_, swidth_);
    Alignment al;
    float total = float(LZERO);
    bool converged = false;
    int iter = 1;
    for (; !converged && iter <= o_.max_iter; ++iter) {
      acc_.zero();
      float p = 0.0f;
      for (int i = 0; i < segs_.count(); ++i) {
        aligner.align(segs_, i, al);
        p += al.log_prob;
        count(i, al);
      }
      p /= float(segs_.count());
      const float delta = p - total;
      converged = iter > 1 && std::fabs(delta) < o_.epsilon;
      if (!converged) update();
      total = p;
      if (rep_.tracing(1)) {
        rep_.printf("Iteration %d: Average LogP =%12.5f", iter, total);
        if (iter > 1)
          rep_.printf("  Change =%12.5f\n", delta);
        else
          rep_.print("\n");
      }
    }
    if (rep_.tracing(1))
      rep_.printf("Estimation %s at iteration %d\n", converged ? "converged" : "aborted", iter);
  }

 private:
  StreamElem& stream(int j, int s) { return hmm_.state(j).streams[s]; }

  void uniform_segmentation() {
    const int ns = N_ - 2;
    const int S = int(swidth_.size());
    // frames[j][s]: the stream-s parts of the frames given to state j.
    std::vector<std::vector<std::vector<const float*>>> frames(
        N_, std::vector<std::vector<const float*>>(S));
    for (int i = 0; i < segs_.count(); ++i) {
      const int len = segs_.length(i);
      const float per_state = float(len) / float(ns);
      if (per_state < 1.0f) raise(2122, strf("UCollectData: segment too short[%d]", len));
      for (int t = 0; t < len; ++t) {
        // HTK's float rounding: (t/per_state)+2 may round up to the next state.
        const int j = int(float(t) / per_state + 2.0f) - 1;
        for (int s = 0; s < S; ++s) frames[j][s].push_back(segs_.frame(i, t) + offsets_[s]);
      }
    }
    for (int j = 1; j <= ns; ++j)
      for (int s = 0; s < S; ++s) {
        StreamElem& se = stream(j, s);
        const std::vector<const float*>& items = frames[j][s];
        const CovKind ck = se.mix[0].pdf->ckind;
        const std::vector<Cluster> cl =
            flat_cluster(items, swidth_[s], se.num_mix(), o_.cluster, ck == CovKind::Full);
        for (int m = 0; m < se.num_mix(); ++m) {
          MixPdf& mp = *se.mix[m].pdf;
          if (mp.ckind != ck) raise(2123, "UniformSegment: different covkind within a mix");
          if (o_.update & UpMixes) se.mix[m].weight = float(cl[m].size) / float(items.size());
          if (o_.update & UpMeans) mp.mean->v = cl[m].mean;
          if (!(o_.update & UpVars)) continue;
          const std::vector<float>& floor = floors_[s];
          if (ck == CovKind::Full) {
            // HTK copies the cluster's inverse covariance and floors its diagonal.
            mp.inv->v = cl[m].inv;
            for (int k = 0; k < swidth_[s]; ++k)
              if (mp.inv->at(k, k) < floor[k]) mp.inv->at(k, k) = floor[k];
          } else {
            for (int k = 0; k < swidth_[s]; ++k)
              mp.var->v[k] = cl[m].var[k] < floor[k] ? floor[k] : cl[m].var[k];
          }
        }
      }
    fix_model_gconsts();
  }

  void fix_model_gconsts() {
    for (int j = 1; j + 1 < N_; ++j)
      for (StreamElem& se : hmm_.state(j).streams)
        for (MixtureElem& me : se.mix)
          if (me.weight > MINMIX) fix_mix_gconst(*me.pdf);
  }

  void count(int seg, const Alignment& al) {
    const int T = segs_.length(seg);
    int last = 0;  // the entry state precedes the first frame
    for (int t = 0; t < T; ++t) {
      const int j = al.state[t];
      if (o_.update & (UpMeans | UpVars | UpMixes))
        for (int s = 0; s < int(swidth_.size()); ++s) {
          StreamElem& se = stream(j, s);
          const int m = al.mix[s][t];
          if (se.num_mix() > 1 && (o_.update & UpMixes)) {
            VecAcc& wa = acc_.weights(se);
            wa.occ += 1.0f;
            wa.sum[m] += 1.0f;
          }
          const MixPdf& mp = *se.mix[m].pdf;
          VecAcc& ma = acc_.mean(*mp.mean);
          VecAcc& va = acc_.var(mp);
          ma.occ += 1.0f;
          va.occ += 1.0f;
          const float* v = segs_.frame(seg, t) + offsets_[s];
          const float* mean = mp.mean->v.data();
          const bool full = mp.ckind == CovKind::Full;
          for (int k = 0; k < swidth_[s]; ++k) {
            const float x = v[k] - mean[k];
            ma.sum[k] += x;
            if (!(o_.update & UpVars)) continue;
            if (!full) {
              va.sum[k] += x * x;
            } else {
              for (int l = 0; l <= k; ++l) va.sum[k * (k + 1) / 2 + l] += x * (v[l] - mean[l]);
            }
          }
        }
      if (o_.update & UpTrans) {
        acc_.occ[last] += 1.0f;
        acc_.tran[size_t(last) * N_ + j] += 1.0f;
        last = j;
        if (t == T - 1) {
          acc_.occ[j] += 1.0f;
          acc_.tran[size_t(j) * N_ + N_ - 1] += 1.0f;
        }
      }
    }
  }

  void update() {
    std::unordered_map<const void*, bool> done;
    const VecAcc* last_mean = nullptr;   // as HTK: the mean handled last
    std::vector<float> old_mean;
    for (int j = 1; j + 1 < N_; ++j)
      for (int s = 0; s < int(swidth_.size()); ++s) {
        StreamElem& se = stream(j, s);
        if (se.num_mix() > 1 && (o_.update & UpMixes)) update_weights(j, s, se);
        if (!(o_.update & (UpMeans | UpVars))) continue;
        for (int m = 0; m < se.num_mix(); ++m) {
          MixPdf& mp = *se.mix[m].pdf;
          if (!done[mp.mean.get()]) {
            VecAcc& ma = acc_.mean(*mp.mean);
            update_mean(j, s, m, ma, mp.mean->v);
            last_mean = &ma;
            done[mp.mean.get()] = true;
          }
          if (!done[cov_key(mp)]) {
            if (o_.update & UpVars) update_var(j, s, m, mp, last_mean->sum);
            done[cov_key(mp)] = true;
          }
        }
      }
    if (o_.update & UpTrans)
      set_transitions(*hmm_.trans, acc_, 2127, "UpTrans: zero occ in state %d", 2190);
  }

  void update_weights(int j, int s, StreamElem& se) {
    const VecAcc& wa = acc_.weights(se);
    if (wa.occ == 0.0f) raise(2127, strf("UpWeights: zero occ i=%d/s=%d", j + 1, s + 1));
    float sum = 0.0f;
    for (int m = 0; m < se.num_mix(); ++m) {
      sum += wa.sum[m];
      se.mix[m].weight = wa.sum[m] / wa.occ;
    }
    if (std::fabs(sum - wa.occ) / sum > 0.001) raise(2190, "UpWeights: mix weight sum error");
  }

  // Leaves the old mean in the accumulator, as HTK does, for update_var.
  void update_mean(int j, int s, int m, VecAcc& ma, std::vector<float>& mean) {
    if (ma.occ == 0.0f)
      raise(2127, strf("UpMeans: zero occ i=%d/s=%d/m=%d", j + 1, s + 1, m + 1));
    for (size_t k = 0; k < mean.size(); ++k) {
      const float x = mean[k] + ma.sum[k] / ma.occ;
      ma.sum[k] = mean[k];
      if (o_.update & UpMeans) mean[k] = x;
    }
  }

  void update_var(int j, int s, int m, MixPdf& mp, const std::vector<float>& old_mean) {
    const VecAcc& va = acc_.var(mp);
    if (va.occ == 0.0f)
      raise(2127, strf("UpVars: zero occ i=%d/s=%d/m=%d", j + 1, s + 1, m + 1));
    const bool shared = var_uses_[cov_key(mp)] > 1;
    const std::vector<float>& floor = floors_[s];
    const std::vector<float>& mean = mp.mean->v;
    const int n = mp.mean->size();
    auto diff = [&](int k) { return shared ? 0.0f : mean[k] - old_mean[k]; };
    if (mp.ckind == CovKind::Full) {
      TriMat& c = *mp.inv;
      for (int k = 0; k < n; ++k) {
        const float x = diff(k);
        for (int l = 0; l < k; ++l) c.at(k, l) = va.sum[k * (k + 1) / 2 + l] / va.occ - x * diff(l);
        const float z = va.sum[k * (k + 1) / 2 + k] / va.occ - x * x;
        c.at(k, k) = z < floor[k] ? floor[k] : z;
      }
      fix_full_gconst(mp, cov_invert(c));
      return;
    }
    std::vector<float>& var = mp.var->v;
    for (int k = 0; k < n; ++k) {
      const float x = diff(k);
      const float z = va.sum[k] / va.occ - x * x;
      var[k] = z < floor[k] ? floor[k] : z;
    }
    fix_gconst(mp);
  }

  HmmSet& hs_;
  HmmDef& hmm_;
  const SegmentStore& segs_;
  const SegmentalKMeansOptions& o_;
  Reporter& rep_;
  const int N_;
  std::vector<int> swidth_, offsets_;
  std::vector<std::vector<float>> floors_;
  std::unordered_map<const void*, int> var_uses_;
  ModelAccs acc_;
};

}  // namespace

void segmental_kmeans(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs,
                      const SegmentalKMeansOptions& o, Reporter& rep) {
  SegmentalKMeans(hs, hmm, segs, o, rep).run();
}

}  // namespace ghtk
