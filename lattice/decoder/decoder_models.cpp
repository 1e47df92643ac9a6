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
  swidth_ = hs.opts.swidth;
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

// Gathers every Gaussian by its dense index, with the stream it serves,
// and every state's streams and mixtures; false if the set has Gaussians
// other than diagonal and full covariance ones (then the compiled set is
// used).
bool DecoderModels::build_exact(const HmmSet& hs) {
  const int S = compiled_.num_states();
  std::vector<const StateInfo*> states(S + 1, nullptr);
  std::vector<std::pair<int, const MixPdf*>> gauss(compiled_.num_gaussians(), {0, nullptr});
  for (const HmmDef* def : hs.physical_hmms())
    for (int j = 1; j + 1 < def->num_states; ++j) {
      const StateInfo* si = def->states[j].get();
      if (si->index < 1 || si->index > S) return false;
      if (si->streams.size() != swidth_.size()) return false;
      if (si->weights && si->weights->size() != static_cast<int>(si->streams.size())) return false;
      states[si->index] = si;
      for (size_t k = 0; k < si->streams.size(); ++k)
        for (const MixtureElem& me : si->streams[k].mix) {
          const MixPdf* mp = me.pdf.get();
          if (!mp || (mp->ckind != CovKind::Diag && mp->ckind != CovKind::Full) ||
              mp->index < 1 || mp->index > static_cast<int>(gauss.size()) ||
              mp->size() != swidth_[k])
            return false;
          if (!gauss[mp->index - 1].second) gauss[mp->index - 1] = {static_cast<int>(k), mp};
        }
    }
  for (const auto& g : gauss)
    if (!g.second) return false;
  gauss_ = StreamGaussians(swidth_, gauss, kBlock);
  first_stream_.assign(S + 2, 0);
  weighted_.assign(S + 1, 0);
  for (int j = 1; j <= S; ++j) {
    first_stream_[j] = static_cast<int>(streams_.size());
    if (!states[j]) continue;
    const StateInfo& si = *states[j];
    weighted_[j] = si.streams.size() > 1 || si.weights;
    for (size_t k = 0; k < si.streams.size(); ++k) {
      Stream st;
      st.first_comp = static_cast<int>(comps_.size());
      st.weight = si.weights ? si.weights->v[k] : 1.0f;
      const auto& mix = si.streams[k].mix;
      for (const MixtureElem& me : mix) {
        float lw = mix.size() == 1 ? 0.0f
                   : me.weight < MINMIX ? static_cast<float>(LZERO)
                                        : static_cast<float>(std::log(me.weight));
        comps_.push_back({me.pdf->index, lw});
      }
      st.end_comp = static_cast<int>(comps_.size());
      streams_.push_back(st);
    }
  }
  first_stream_[S + 1] = static_cast<int>(streams_.size());
  return true;
}

LikelihoodCache DecoderModels::make_cache() const {
  LikelihoodCache c;
  c.state.assign(num_states() + 1, 0.0f);
  c.state_stamp.assign(num_states() + 1, -1);
  c.gauss = gauss_.make_cache();
  return c;
}

// HRec's cSOutP: one component's density, or the components log-added
// with their weights, in single precision.
float DecoderModels::exact_stream(const Stream& s, const float* x, int stamp,
                                  LikelihoodCache& c) const {
  auto gauss = [&](int m) { return gauss_.log_prob(m - 1, x, stamp, c.gauss) + det_; };
  if (s.end_comp - s.first_comp == 1) return gauss(comps_[s.first_comp].gauss);
  float bx = static_cast<float>(LZERO);
  for (int k = s.first_comp; k < s.end_comp; ++k) {
    const float wt = comps_[k].log_weight;
    if (static_cast<double>(wt) > LMINMIX) bx = static_cast<float>(ladd(bx, wt + gauss(comps_[k].gauss)));
  }
  return bx;
}

// HRec's cPOutP: one stream without weights as it is, else the weighted
// sum of the streams.
float DecoderModels::exact_state(int j, const float* x, int stamp, LikelihoodCache& c) const {
  const int b = first_stream_[j], e = first_stream_[j + 1];
  if (!weighted_[j]) return exact_stream(streams_[b], x, stamp, c);
  float outp = 0.0f;
  for (int k = b; k < e; ++k) outp += streams_[k].weight * exact_stream(streams_[k], x, stamp, c);
  return outp;
}

int DecoderModels::find(const std::string& logical) const {
  auto it = logical_.find(logical);
  return it == logical_.end() ? -1 : it->second;
}

}  // namespace ghtk
