#include "hmmdefs/train/segment_baum_welch.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

class SegmentBaumWelch {
 public:
  SegmentBaumWelch(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs, const SegmentBaumWelchOptions& o,
                 Reporter& rep)
      : hs_(hs), hmm_(hmm), segs_(segs), o_(o), rep_(rep), N_(hmm.num_states),
        S_(hs.opts.num_streams()), swidth_(hs.opts.swidth), offsets_(stream_offsets(swidth_)),
        floors_(variance_floors(hs, o.min_var)), var_uses_(variance_uses(hs)),
        acc_(hmm, swidth_) {
    for (int j = 1; j + 1 < N_; ++j)
      for (const StreamElem& se : hmm_.state(j).streams) max_mix_ = std::max(max_mix_, se.num_mix());
    const int T = max_t_ = segs.max_length();
    alpha_.resize(size_t(N_) * T);
    beta_.resize(size_t(N_) * T);
    outp_.resize(size_t(N_) * T);
    if (max_mix_ > 1) mixp_.resize(size_t(N_) * T * S_ * max_mix_);
    if (S_ > 1) strp_.resize(size_t(N_) * T * S_);
    occr_.resize(N_);
    zot_.resize(hs.opts.vec_size);
  }

  void run() {
    float old_p = float(LZERO);
    bool converged = false;
    int iter = 0;
    do {
      acc_.zero();
      float new_p = 0.0f;
      ++iter;
      int used = 0;
      for (int seg = 0; seg < segs_.count(); ++seg) {
        T_ = segs_.length(seg);
        set_outp(seg);
        const double ap = set_alpha();
        if (ap > LSMALL) {
          const double bp = set_beta();
          const float pr = float((ap + bp) / 2.0);  // HTK averages to reduce numeric error
          new_p += pr;
          ++used;
          accumulate(seg, pr);
        } else if (rep_.tracing(1)) {
          rep_.printf("Example %d skipped\n", seg + 1);
        }
      }
      if (used == 0) raise(2226, "ReEstimateModel: No Usable Training Examples");
      update();
      new_p /= float(used);
      const float delta = new_p - old_p;
      old_p = new_p;
      converged = std::fabs(delta) < o_.epsilon;
      if (rep_.tracing(1)) {
        rep_.printf("Ave LogProb at iter %d = %10.5f using %d examples", iter, old_p, used);
        if (iter > 1) rep_.printf("  change = %10.5f", delta);
        rep_.print("\n");
        rep_.flush();
      }
    } while (iter < o_.max_iter && !converged);
    if (rep_.tracing(1))
      rep_.printf("Estimation %s at iteration %d\n", converged ? "converged" : "aborted", iter);
  }

 private:
  // Matrices indexed [state][t] with rows of length max T.
  size_t at(int j, int t) const { return size_t(j) * max_t_ + t; }
  double& A(int j, int t) { return alpha_[at(j, t)]; }
  double& B(int j, int t) { return beta_[at(j, t)]; }
  float& O(int j, int t) { return outp_[at(j, t)]; }
  float& M(int j, int t, int s, int m) {
    return mixp_[((at(j, t) * S_) + s) * max_mix_ + m];
  }
  float& SP(int j, int t, int s) { return strp_[at(j, t) * S_ + s]; }
  float a(int i, int j) const { return hmm_.trans->log_prob(i, j); }

  void set_outp(int seg) {
    for (int t = 0; t < T_; ++t) {
      const float* x = segs_.frame(seg, t);
      for (int j = 1; j + 1 < N_; ++j) {
        const StateInfo& si = hmm_.state(j);
        if (max_mix_ > 1) {
          float prob = 0.0f;
          for (int s = 0; s < S_; ++s) {
            const StreamElem& se = si.streams[s];
            float sp = float(LZERO);
            for (int m = 0; m < se.num_mix(); ++m) {
              const float w = se.mix[m].weight;
              if (w > MINMIX) {
                const float lx = mix_logp(*se.mix[m].pdf, x + offsets_[s]);
                M(j, t, s, m) = lx;
                sp = float(log_add(sp, std::log(double(w)) + lx));
              } else {
                M(j, t, s, m) = float(LZERO);
              }
            }
            if (S_ > 1) SP(j, t, s) = sp;
            prob += sp;  // HRest ignores stream weights here
          }
          O(j, t) = prob;
        } else if (S_ > 1) {
          float prob = 0.0f;
          for (int s = 0; s < S_; ++s) {
            const float sp = mix_logp(*si.streams[s].mix[0].pdf, x + offsets_[s]);
            SP(j, t, s) = sp;
            prob += sp;
          }
          O(j, t) = prob;
        } else {
          O(j, t) = state_logp(si, swidth_, x);
        }
      }
    }
  }

  double set_alpha() {
    A(0, 0) = 0.0;
    for (int j = 1; j + 1 < N_; ++j) {
      const double aj = a(0, j);
      A(j, 0) = aj < LSMALL ? LZERO : aj + O(j, 0);
    }
    A(N_ - 1, 0) = LZERO;
    for (int t = 1; t < T_; ++t) {
      for (int j = 1; j + 1 < N_; ++j) {
        double x = LZERO;
        for (int i = 1; i + 1 < N_; ++i) {
          const double aij = a(i, j);
          if (aij > LSMALL) x = log_add(x, A(i, t - 1) + aij);
        }
        A(j, t) = x + O(j, t);
      }
      A(0, t) = A(N_ - 1, t) = LZERO;
    }
    double x = LZERO;
    for (int i = 1; i + 1 < N_; ++i) {
      const double ai = a(i, N_ - 1);
      if (ai > LSMALL) x = log_add(x, A(i, T_ - 1) + ai);
    }
    A(N_ - 1, T_ - 1) = x;
    return x;
  }

  double set_beta() {
    B(N_ - 1, T_ - 1) = 0.0;
    for (int i = 1; i + 1 < N_; ++i) B(i, T_ - 1) = a(i, N_ - 1);
    B(0, T_ - 1) = LZERO;
    for (int t = T_ - 2; t >= 0; --t) {
      for (int i = 0; i < N_; ++i) B(i, t) = LZERO;
      for (int j = 1; j + 1 < N_; ++j) {
        const double x = O(j, t + 1) + B(j, t + 1);
        for (int i = 1; i + 1 < N_; ++i) {
          const double aij = a(i, j);
          if (aij > LSMALL) B(i, t) = log_add(B(i, t), x + aij);
        }
      }
    }
    double x = LZERO;
    for (int j = 1; j + 1 < N_; ++j) {
      const double aj = a(0, j);
      if (aj > LSMALL) x = log_add(x, B(j, 0) + aj + O(j, 0));
    }
    B(0, 0) = x;
    return x;
  }

  void accumulate(int seg, double pr) {
    // State occupations of the segment.
    occr_[0] = 1.0f;
    for (int i = 1; i + 1 < N_; ++i) {
      double x = LZERO;
      for (int t = 0; t < T_; ++t) x = log_add(x, A(i, t) + B(i, t));
      x -= pr;
      occr_[i] = x > MINEARG ? float(std::exp(x)) : 0.0f;
    }
    if (o_.update & UpTrans) count_transitions(pr);
    if (o_.update & (UpMeans | UpVars | UpMixes))
      for (int j = 1; j + 1 < N_; ++j)
        for (int s = 0; s < S_; ++s) count_stream(seg, j, s, pr);
  }

  void count_transitions(double pr) {
    float* tran = acc_.tran.data();
    std::vector<float>& tocc = acc_.occ;
    for (int i = 1; i + 1 < N_; ++i) tocc[i] += occr_[i];
    for (int j = 1; j + 1 < N_; ++j) {
      const double aj = a(0, j);
      if (aj > LSMALL) {
        const double x = aj + O(j, 0) + B(j, 0) - pr;
        if (x > MINEARG) {
          const double y = std::exp(x);
          tran[j] = float(tran[j] + y);
          tocc[0] = float(tocc[0] + y);
        }
      }
    }
    for (int i = 1; i + 1 < N_; ++i)
      for (int j = 1; j + 1 < N_; ++j) {
        const double aij = a(i, j);
        if (aij <= LSMALL) continue;
        double x = LZERO;
        for (int t = 0; t + 1 < T_; ++t) x = log_add(x, A(i, t) + aij + O(j, t + 1) + B(j, t + 1));
        x -= pr;
        if (x > MINEARG) tran[size_t(i) * N_ + j] = float(tran[size_t(i) * N_ + j] + std::exp(x));
      }
    for (int i = 1; i + 1 < N_; ++i) {
      const double ai = a(i, N_ - 1);
      if (ai > LSMALL) {
        const double x = ai + A(i, T_ - 1) - pr;
        if (x > MINEARG)
          tran[size_t(i) * N_ + N_ - 1] = float(tran[size_t(i) * N_ + N_ - 1] + std::exp(x));
      }
    }
  }

  void count_stream(int seg, int j, int s, double pr) {
    StreamElem& se = hmm_.state(j).streams[s];
    VecAcc& wa = acc_.weights(se);
    const int nmix = se.num_mix();
    const int width = swidth_[s];
    for (int m = 0; m < nmix; ++m) {
      const MixtureElem& me = se.mix[m];
      if (me.weight <= MINMIX) continue;
      const MixPdf& mp = *me.pdf;
      VecAcc& ma = acc_.mean(*mp.mean);
      VecAcc& va = acc_.var(mp);
      const bool full = mp.ckind == CovKind::Full;
      const float w = float(std::log(double(me.weight)));
      const float* mean = mp.mean->v.data();
      for (int t = 0; t < T_; ++t) {
        const float* ot = segs_.frame(seg, t) + offsets_[s];
        for (int k = 0; k < width; ++k) zot_[k] = ot[k] - mean[k];
        double lr;
        if (nmix == 1) {
          lr = A(j, t) + B(j, t) - pr;
        } else {
          if (t == 0) {
            lr = a(0, j);
          } else {
            lr = LZERO;
            for (int i = 1; i + 1 < N_; ++i) {
              const double aij = a(i, j);
              if (aij > LSMALL) lr = log_add(lr, A(i, t - 1) + aij);
            }
          }
          if (lr > LSMALL) {
            lr += double(M(j, t, s, m) + w) + B(j, t) - pr;
            if (S_ > 1)
              for (int ss = 0; ss < S_; ++ss)
                if (ss != s) lr += SP(j, t, ss);
          }
        }
        if (lr <= MINEARG) continue;
        const double y = std::exp(lr);
        if (o_.update & UpMixes) {
          wa.occ = float(wa.occ + y);
          wa.sum[m] = float(wa.sum[m] + y);
        }
        if (o_.update & UpMeans) {
          ma.occ = float(ma.occ + y);
          for (int k = 0; k < width; ++k) ma.sum[k] = float(ma.sum[k] + zot_[k] * y);
        }
        if (o_.update & UpVars) {
          va.occ = float(va.occ + y);
          if (!full) {
            for (int k = 0; k < width; ++k) va.sum[k] = float(va.sum[k] + (zot_[k] * zot_[k]) * y);
          } else {
            float* tri = va.sum.data();
            for (int k = 0; k < width; ++k)
              for (int l = 0; l <= k; ++l, ++tri) *tri = float(*tri + (zot_[k] * zot_[l]) * y);
          }
        }
      }
    }
  }

  void update() {
    old_means_.clear();
    if (o_.update & UpTrans)
      set_transitions(*hmm_.trans, acc_, 2222, "RestTransP: Zero state %d occupation count", 0);
    if (o_.update & (UpMeans | UpVars | UpMixes))
      for (int j = 1; j + 1 < N_; ++j)
        for (int s = 0; s < S_; ++s) update_stream(j, s);
    if (o_.update & UpVars) fix_all_mix_gconsts(hs_);
  }

  void update_stream(int j, int s) {
    StreamElem& se = hmm_.state(j).streams[s];
    const int nmix = se.num_mix();
    if (o_.update & UpMixes) {
      const VecAcc& wa = acc_.weights(se);
      if (wa.occ == 0.0f) raise(2222, "RestMixWeights: Zero weight occupation count");
      for (int m = 0; m < nmix; ++m) {
        const float x = wa.sum[m] / wa.occ;
        if (x > 1.0f)
          raise(2290, strf("RestMixWeights: Mix wt>1 in %d.%d.%d", j + 1, s + 1, m + 1));
        se.mix[m].weight = x > MINMIX ? x : 0.0f;
      }
    }
    for (int m = 0; m < nmix; ++m) {
      MixtureElem& me = se.mix[m];
      if (me.weight <= MINMIX) continue;
      MixPdf& mp = *me.pdf;
      std::vector<float>& mean = mp.mean->v;
      // A tied mean is updated once; its old value serves every user.
      auto old = old_means_.find(mp.mean.get());
      if (old == old_means_.end()) {
        old = old_means_.emplace(mp.mean.get(), mean).first;
        if (o_.update & UpMeans) {
          VecAcc& ma = acc_.mean(*mp.mean);
          if (ma.occ == 0.0f) raise(2222, "RestMean: Zero mean occupation count");
          for (size_t k = 0; k < mean.size(); ++k) mean[k] = mean[k] + ma.sum[k] / ma.occ;
        }
      }
      if ((o_.update & UpVars) && !update_var(mp, s, old->second)) {
        if (nmix == 1) raise(2222, strf("RestStream: Zero Covariance in %d.%d", j + 1, s + 1));
        rep_.warning(2225, strf("RestStream: Defunct Mix %d.%d.%d", j + 1, s + 1, m + 1));
        me.weight = 0.0f;
      }
    }
    if (nmix > 1) floor_weights(se);
  }

  // False when a variance falls below VDEFUNCT (HTK leaves the components
  // before it updated).
  bool update_var(MixPdf& mp, int s, const std::vector<float>& old_mean) {
    const VecAcc& va = acc_.var(mp);
    if (va.occ == 0.0f) raise(2222, "RestCoVar: Zero variance occupation count");
    const bool shared = var_uses_[cov_key(mp)] > 1;
    if (mp.ckind == CovKind::Full) {
      // RestCoVar's full case: no VDEFUNCT test, the diagonal floored.
      const int n = mp.mean->size();
      TriMat& c = *mp.inv;
      auto diff = [&](int k) { return shared ? 0.0f : mp.mean->v[k] - old_mean[k]; };
      for (int k = 0; k < n; ++k) {
        const float dk = diff(k);
        for (int l = 0; l < k; ++l) c.at(k, l) = va.sum[k * (k + 1) / 2 + l] / va.occ - dk * diff(l);
        const float z = va.sum[k * (k + 1) / 2 + k] / va.occ - dk * dk;
        c.at(k, k) = z < floors_[s][k] ? floors_[s][k] : z;
      }
      fix_full_gconst(mp, cov_invert(c));
      return true;
    }
    const std::vector<float>& mean = mp.mean->v;
    std::vector<float>& var = mp.var->v;
    for (size_t k = 0; k < var.size(); ++k) {
      const float d = shared ? 0.0f : mean[k] - old_mean[k];
      float x = va.sum[k] / va.occ - d * d;
      if (x < floors_[s][k]) x = floors_[s][k];
      if (x < o_.v_defunct) return false;
      var[k] = x;
    }
    fix_gconst(mp);
    return true;
  }

  void floor_weights(StreamElem& se) {
    const float floor = o_.mix_floor;
    float sum = 0.0f, fsum = 0.0f;
    for (MixtureElem& me : se.mix) {
      if (me.weight > floor) {
        sum += me.weight;
      } else {
        fsum += floor;
        me.weight = floor;
      }
    }
    if (fsum > 1.0f) raise(2223, "FloorMixes: Floor sum too large");
    const float scale = (1.0f - fsum) / sum;
    for (MixtureElem& me : se.mix)
      if (me.weight > floor) me.weight *= scale;
  }

  HmmSet& hs_;
  HmmDef& hmm_;
  const SegmentStore& segs_;
  const SegmentBaumWelchOptions& o_;
  Reporter& rep_;
  const int N_, S_;
  std::vector<int> swidth_, offsets_;
  std::vector<std::vector<float>> floors_;
  std::unordered_map<const void*, int> var_uses_;
  int max_mix_ = 1;
  int max_t_ = 0;   // row length of the [state][t] matrices
  int T_ = 0;
  std::vector<double> alpha_, beta_;
  std::vector<float> outp_, mixp_, strp_, occr_, zot_;
  ModelAccs acc_;
  std::unordered_map<const ParamVec*, std::vector<float>> old_means_;
};

}  // namespace

void segment_baum_welch(HmmSet& hs, HmmDef& hmm, const SegmentStore& segs,
                        const SegmentBaumWelchOptions& o, Reporter& rep) {
  SegmentBaumWelch(hs, hmm, segs, o, rep).run();
}

}  // namespace ghtk
