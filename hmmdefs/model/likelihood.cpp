#include "hmmdefs/model/likelihood.h"

#include <Eigen/Core>
#include <cmath>
#include <unordered_map>

#include "htkio/base/error.h"

namespace ghtk {

namespace {
using ArrayMap = Eigen::Map<const Eigen::ArrayXf>;
}  // namespace

// HTK's DOutP/IDOutP/FOutP, single precision as there.
double gaussian_log_prob(const MixPdf& mp, const float* x) {
  int n = mp.size();
  const float* mu = mp.mean->v.data();
  float sum = mp.gconst;
  switch (mp.ckind) {
    case CovKind::Diag:
      for (int i = 0; i < n; ++i) {
        float d = x[i] - mu[i];
        sum += d * d / mp.var->v[i];
      }
      break;
    case CovKind::InvDiag:
      for (int i = 0; i < n; ++i) {
        float d = x[i] - mu[i];
        sum += d * d * mp.var->v[i];
      }
      break;
    case CovKind::Full: {
      std::vector<float> d(n);
      for (int i = 0; i < n; ++i) d[i] = x[i] - mu[i];
      float off = 0.0f;
      for (int j = 0; j < n; ++j)
        for (int i = j + 1; i < n; ++i) off += d[i] * d[j] * mp.inv->at(i, j);
      sum = 2 * off + mp.gconst;
      for (int i = 0; i < n; ++i) sum += d[i] * d[i] * mp.inv->at(i, i);
      break;
    }
    default:
      raise(7001, "MOutP: covariance kind not implemented");
  }
  return static_cast<float>(-0.5 * sum);
}

double stream_log_prob(const StreamElem& se, const float* x) {
  if (se.num_mix() == 1) return gaussian_log_prob(*se.mix[0].pdf, x);
  double bx = LZERO;
  for (const MixtureElem& me : se.mix) {
    float wt = me.weight < MINMIX ? static_cast<float>(LZERO) : static_cast<float>(std::log(static_cast<double>(me.weight)));
    if (wt > LMINMIX) bx = log_add(bx, wt + gaussian_log_prob(*me.pdf, x));
  }
  return static_cast<float>(bx);
}

double state_log_prob(const HmmOptions& opts, const StateInfo& si, const float* frame) {
  int nstreams = static_cast<int>(si.streams.size());
  if (nstreams == 1 && !si.weights) return stream_log_prob(si.streams[0], frame);
  float bx = 0.0f;
  for (int s = 0; s < nstreams; ++s) {
    bx += si.weights->v[s] * static_cast<float>(stream_log_prob(si.streams[s], frame));
    frame += opts.swidth[s];
  }
  return bx;
}

CompiledHmmSet::CompiledHmmSet(const HmmSet& hs) : vec_size_(hs.opts.vec_size) {
  // Their streams need the frame's VQ symbols or pool (tied_discrete.h).
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(7071, "CompiledHmmSet: tied-mixture and discrete HMM sets are not supported by this tool yet");
  states_.resize(hs.num_states_indexed() + 1);
  gauss_.resize(hs.num_mix_indexed() + 1);
  std::vector<bool> state_done(states_.size(), false);
  std::unordered_map<const MixPdf*, int> slot;  // Gaussians without an index get extra slots
  auto add_gauss = [&](const MixPdf& mp) {
    auto it = slot.find(&mp);
    if (it != slot.end()) return it->second;
    int g = mp.index > 0 ? mp.index : static_cast<int>(gauss_.size());
    if (g == static_cast<int>(gauss_.size())) gauss_.emplace_back();
    Gauss& G = gauss_[g];
    G.dim = mp.size();
    G.gconst = mp.gconst;
    const std::vector<float>& mu = mp.mean->v;
    if (mp.ckind == CovKind::Diag || mp.ckind == CovKind::InvDiag) {
      G.offset = static_cast<int>(mean_.size());
      mean_.insert(mean_.end(), mu.begin(), mu.end());
      for (float v : mp.var->v) ivar_.push_back(mp.ckind == CovKind::Diag ? 1.0f / v : v);
    } else if (mp.ckind == CovKind::Full) {
      G.full = true;
      G.offset = static_cast<int>(full_.size());
      full_.insert(full_.end(), mu.begin(), mu.end());
      for (int i = 0; i < G.dim; ++i)
        for (int j = 0; j < G.dim; ++j) full_.push_back(mp.inv->at(i, j));
    } else {
      raise(7001, "CompiledHmmSet: covariance kind not implemented");
    }
    slot[&mp] = g;
    return g;
  };
  for (const HmmDef* hmm : hs.physical_hmms())
    for (const auto& sp : hmm->states) {
      if (!sp) continue;
      const StateInfo& si = *sp;
      if (si.index <= 0 || si.index >= static_cast<int>(states_.size()))
        raise(7091, "CompiledHmmSet: state indexes not set (call HmmSet::set_indexes)");
      if (state_done[si.index]) continue;
      state_done[si.index] = true;
      State& st = states_[si.index];
      st.first_stream = static_cast<int>(streams_.size());
      st.num_streams = static_cast<int>(si.streams.size());
      st.weighted = !(st.num_streams == 1 && !si.weights);
      int x_offset = 0;
      for (int s = 0; s < st.num_streams; ++s) {
        const StreamElem& se = si.streams[s];
        Stream str;
        str.first_comp = static_cast<int>(comps_.size());
        str.x_offset = x_offset;
        str.weight = si.weights ? si.weights->v[s] : 1.0f;
        x_offset += hs.opts.swidth[s];
        if (se.num_mix() == 1) {  // HTK ignores the weight of a lone component
          comps_.push_back({add_gauss(*se.mix[0].pdf), 0.0f});
        } else {
          for (const MixtureElem& me : se.mix) {
            float wt = me.weight < MINMIX ? static_cast<float>(LZERO) : static_cast<float>(std::log(static_cast<double>(me.weight)));
            if (wt > LMINMIX) comps_.push_back({add_gauss(*me.pdf), wt});
          }
        }
        str.num_comp = static_cast<int>(comps_.size()) - str.first_comp;
        streams_.push_back(str);
      }
    }
}

double CompiledHmmSet::gaussian_log_prob(int m, const float* x) const {
  const Gauss& g = gauss_[m];
  if (!g.full) {
    ArrayMap xv(x, g.dim), mu(mean_.data() + g.offset, g.dim), iv(ivar_.data() + g.offset, g.dim);
    return -0.5 * (g.gconst + ((xv - mu).square() * iv).sum());
  }
  const float* mu = full_.data() + g.offset;
  Eigen::Map<const Eigen::MatrixXf> a(mu + g.dim, g.dim, g.dim);
  Eigen::Map<const Eigen::VectorXf> xv(x, g.dim), mv(mu, g.dim);
  if (g.dim <= 128) {  // a fixed-capacity scratch: no allocation per call
    Eigen::Matrix<float, Eigen::Dynamic, 1, 0, 128, 1> d = xv - mv;
    return -0.5 * (g.gconst + d.dot(a * d));
  }
  Eigen::VectorXf d = xv - mv;
  return -0.5 * (g.gconst + d.dot(a * d));
}

double CompiledHmmSet::stream_log_prob(const Stream& s, const float* frame) const {
  const float* x = frame + s.x_offset;
  const Comp* c = comps_.data() + s.first_comp;
  if (s.num_comp == 1 && c->log_weight == 0.0f) return gaussian_log_prob(c->gauss, x);
  double bx = LZERO;
  for (int k = 0; k < s.num_comp; ++k) bx = log_add(bx, c[k].log_weight + gaussian_log_prob(c[k].gauss, x));
  return bx;
}

double CompiledHmmSet::state_log_prob(int j, const float* frame) const {
  const State& st = states_[j];
  const Stream* s = streams_.data() + st.first_stream;
  if (!st.weighted) return stream_log_prob(s[0], frame);
  double bx = 0.0;
  for (int k = 0; k < st.num_streams; ++k) bx += s[k].weight * stream_log_prob(s[k], frame);
  return bx;
}

}  // namespace ghtk
