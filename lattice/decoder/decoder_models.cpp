#include "lattice/decoder/decoder_models.h"

#include <cmath>
#include <map>

namespace ghtk {

namespace {

// One model's tables before they are packed into the arena.
struct HmmTables {
  std::vector<int> lo, hi, state;
  std::vector<float> trans;
};

DecoderHmm compile_hmm(const HmmDef& def, HmmTables& tb) {
  DecoderHmm h;
  h.name = def.name;
  h.n = def.num_states;
  const int N = h.n;
  tb.trans = def.trans->logp;
  auto t = [&](int i, int j) { return tb.trans[i * N + j]; };
  tb.state.assign(N, 0);
  for (int j = 1; j + 1 < N; ++j) tb.state[j] = def.states[j]->index;
  tb.lo.assign(N, 0);
  tb.hi.assign(N, 0);
  // HTK's CreateSEIndex: the first and last state with a transition into
  // j; the entry state is not a predecessor of the exit (tee handled apart).
  for (int j = 1; j < N; ++j) {
    int lo = (j == N - 1) ? 1 : 0, hi = N - 2;
    while (lo < N - 1 && !(t(lo, j) > LSMALL)) ++lo;
    while (hi > 0 && !(t(hi, j) > LSMALL)) --hi;
    if (lo > hi) lo = (j == N - 1) ? 1 : 0, hi = N - 2;
    tb.lo[j] = lo;
    tb.hi[j] = hi;
  }
  h.tee = t(0, N - 1) > LSMALL;
  h.forward_only = true;
  for (int j = 1; j < N - 1; ++j) h.forward_only = h.forward_only && tb.hi[j] <= j;
  return h;
}

// HTK's LAdd (HMath), in double.
double ladd(double x, double y) {
  if (x < y) std::swap(x, y);
  double diff = y - x;
  if (diff < -std::log(-LZERO)) return x < LSMALL ? LZERO : x;
  return x + std::log(1.0 + std::exp(diff));
}

}  // namespace

DecoderModels::DecoderModels(const HmmSet& hs) : compiled_(hs) {
  parm_kind_ = hs.opts.parm_kind;
  std::map<const HmmDef*, int> index;
  std::vector<size_t> offset;
  for (const HmmDef* def : hs.physical_hmms()) {
    index[def] = static_cast<int>(hmms_.size());
    HmmTables tb;
    hmms_.push_back(compile_hmm(*def, tb));
    offset.push_back(arena_.size());
    for (const auto* v : {&tb.lo, &tb.hi, &tb.state})
      for (int x : *v) arena_.push_back(static_cast<uint32_t>(x));
    for (float f : tb.trans) {
      uint32_t w;
      __builtin_memcpy(&w, &f, 4);
      arena_.push_back(w);
    }
  }
  // The arena is complete: point the models into it.
  for (size_t i = 0; i < hmms_.size(); ++i) {
    DecoderHmm& h = hmms_[i];
    const uint32_t* base = arena_.data() + offset[i];
    h.lo = reinterpret_cast<const int*>(base);
    h.hi = h.lo + h.n;
    h.state = h.hi + h.n;
    h.trans = reinterpret_cast<const float*>(base + 3 * h.n);
  }
  for (const auto& name : hs.logical_names()) {
    const HmmDef* def = hs.find_logical(name);
    if (def && index.count(def)) logical_[name] = index[def];
  }
  exact_ = build_exact(hs);
}

// Gathers every Gaussian by its dense index into lane-interleaved arrays
// and every state's mixture; false if the set is not single-stream
// diagonal (then the compiled set is used).
bool DecoderModels::build_exact(const HmmSet& hs) {
  const int S = compiled_.num_states();
  std::vector<const StateInfo*> states(S + 1, nullptr);
  std::vector<const MixPdf*> gauss(compiled_.num_gaussians() + 1, nullptr);
  for (const HmmDef* def : hs.physical_hmms())
    for (int j = 1; j + 1 < def->num_states; ++j) {
      const StateInfo* si = def->states[j].get();
      if (si->index < 1 || si->index > S) return false;
      if (si->streams.size() != 1 || si->weights) return false;
      states[si->index] = si;
      for (const MixtureElem& me : si->streams[0].mix) {
        const MixPdf* mp = me.pdf.get();
        if (!mp || mp->ckind != CovKind::Diag || mp->index < 1 ||
            mp->index >= static_cast<int>(gauss.size()))
          return false;
        gauss[mp->index] = mp;
      }
    }
  const int dim = compiled_.vec_size();
  const int ngauss = static_cast<int>(gauss.size()) - 1;
  gauss_ = GaussBlocks(ngauss, dim, kBlock);
  for (int m = 1; m <= ngauss; ++m) {
    const MixPdf* mp = gauss[m];
    if (!mp) continue;
    if (mp->size() != dim) return false;
    gauss_.set(m - 1, mp->mean->v.data(), mp->var->v.data(), mp->gconst);
  }
  first_comp_.assign(S + 2, 0);
  for (int j = 1; j <= S; ++j) {
    first_comp_[j] = static_cast<int>(comps_.size());
    if (!states[j]) continue;
    const auto& mix = states[j]->streams[0].mix;
    for (const MixtureElem& me : mix) {
      float lw = mix.size() == 1 ? 0.0f
                 : me.weight < MINMIX ? static_cast<float>(LZERO)
                                      : static_cast<float>(std::log(me.weight));
      comps_.push_back({me.pdf->index, lw});
    }
  }
  first_comp_[S + 1] = static_cast<int>(comps_.size());
  return true;
}

LikelihoodCache DecoderModels::make_cache() const {
  LikelihoodCache c;
  c.state.assign(num_states() + 1, 0.0f);
  c.state_stamp.assign(num_states() + 1, -1);
  c.group.assign(static_cast<size_t>(gauss_.num_groups()) * gauss_.group_size(), 0.0f);
  c.group_stamp.assign(gauss_.num_groups(), -1);
  return c;
}

float DecoderModels::exact_state(int j, const float* x, int stamp, LikelihoodCache& c) const {
  auto gauss = [&](int m) {
    const int b = (m - 1) / gauss_.group_size();
    if (c.group_stamp[b] != stamp) {
      gauss_.eval(b, x, c.group.data() + static_cast<size_t>(b) * gauss_.group_size());
      c.group_stamp[b] = stamp;
    }
    return c.group[m - 1];
  };
  const int b = first_comp_[j], e = first_comp_[j + 1];
  if (e - b == 1) return gauss(comps_[b].gauss);
  float bx = static_cast<float>(LZERO);
  for (int k = b; k < e; ++k) {
    const float wt = comps_[k].log_weight;
    if (static_cast<double>(wt) > LMINMIX) {
      float px = gauss(comps_[k].gauss);
      bx = static_cast<float>(ladd(bx, wt + px));
    }
  }
  return bx;
}

int DecoderModels::find(const std::string& logical) const {
  auto it = logical_.find(logical);
  return it == logical_.end() ? -1 : it->second;
}

}  // namespace ghtk
