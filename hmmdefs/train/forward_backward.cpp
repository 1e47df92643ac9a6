#include "hmmdefs/train/forward_backward.h"

#include <algorithm>
#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::fb {

int min_duration(const FlatTrans& t) {
  const int N = t.n;
  // Shortest path from state 1 to N; entering an emitting state costs one
  // frame, entering the exit costs none. Bellman-Ford: N is small.
  std::vector<int> d(N + 1, N + 1);
  d[1] = 0;
  for (int pass = 0; pass < N; ++pass) {
    bool changed = false;
    for (int i = 1; i < N; ++i) {
      if (d[i] > N) continue;
      for (int j = 2; j <= N; ++j) {
        if (i == j || t.a(i, j) <= LSMALL) continue;
        const int dj = d[i] + (j == N ? 0 : 1);
        if (dj < d[j]) d[j] = dj, changed = true;
      }
    }
    if (!changed) break;
  }
  return d[N] > N ? -1 : d[N];
}

void FlatTrans::index_arcs() {
  const int N = n;
  succ.clear(), pred.clear(), all.clear();
  succ_off.assign(N + 2, 0);
  pred_off.assign(N + 2, 0);
  for (int i = 1; i <= N; ++i) {
    succ_off[i] = static_cast<int>(succ.size());
    if (i > 1 && i < N)
      for (int j = 2; j < N; ++j)
        if (a(i, j) > LSMALL) succ.push_back({i, j, a(i, j)});
  }
  succ_off[N + 1] = static_cast<int>(succ.size());
  for (int j = 1; j <= N; ++j) {
    pred_off[j] = static_cast<int>(pred.size());
    if (j > 1 && j < N)
      for (int i = 2; i < N; ++i)
        if (a(i, j) > LSMALL) pred.push_back({i, j, a(i, j)});
  }
  pred_off[N + 1] = static_cast<int>(pred.size());
  for (int i = 1; i < N; ++i)
    for (int j = 2; j <= N; ++j)
      if (a(i, j) > LSMALL) all.push_back({i, j, a(i, j)});
}

ForwardBackward::ForwardBackward(const FlatSet& set, PruneSettings prune, UpdateFlags flags)
    : set_(set),
      prune_(prune),
      flags_(flags),
      state_cache_(set.states.size(), 0.0),
      state_seen_(set.states.size(), 0.0),
      state_stamp_(set.states.size(), 0),
      stream_cache_(set.streams.size(), 0.0f),
      stream_stamp_(set.streams.size(), 0),
      comp_cache_(set.comps.size(), 0.0),
      comp_stamp_(set.streams.size(), 0),
      gcache_(set.gaussians.make_cache()),
      occt_(1, 0.0) {}

// A stream's output probability as HTK's ShStrP forms it: one component's
// density as it is, several summed with LAdd, rounded to float each step.
float ForwardBackward::stream_prob(int k, const float* x) {
  if (stream_stamp_[k] == stamp_) return stream_cache_[k];
  const FlatStream& st = set_.streams[k];
  float p;
  if (st.n_comp == 1) {
    p = gauss_prob(set_.comps[st.first_comp].gauss, x);
  } else {
    p = static_cast<float>(LZERO);
    for (int m = 0; m < st.n_comp; ++m) {
      const MixComp& c = set_.comps[st.first_comp + m];
      if (c.log_weight > LMINMIX) {
        const float wp = static_cast<float>(c.log_weight) + gauss_prob(c.gauss, x);
        p = static_cast<float>(log_add(p, wp));
      }
    }
  }
  stream_stamp_[k] = stamp_;
  stream_cache_[k] = p;
  return p;
}

// A state's output probability as HTK's Setotprob forms it: with several
// streams the sum of the streams' values, without their weights. A state
// met again in the same frame (a shared state, or a model used twice) has
// HTK's value for it: the sum over streams of (total - stream), halved.
double ForwardBackward::state_prob(int s, const float* x) {
  if (state_stamp_[s] == stamp_) return set_.n_streams() == 1 ? state_cache_[s] : state_seen_[s];
  const int first = set_.states[s].first_stream, S = set_.n_streams();
  float total = 0.0f;
  if (S == 1) {
    total = stream_prob(first, x);
  } else {
    for (int k = 0; k < S; ++k) total += stream_prob(first + k, x);
    float others = 0.0f;
    for (int k = 0; k < S; ++k) others += total - stream_cache_[first + k];
    state_seen_[s] = others / 2;
  }
  state_stamp_[s] = stamp_;
  state_cache_[s] = total;
  return total;
}

// Output probabilities of the emitting states of models q_lo-1..q_hi at t
// (HTK's Setotprob, which goes from the last model to the first).
void ForwardBackward::set_out_probs(int t, int q_hi, int q_lo) {
  if (q_lo > 1) --q_lo;
  Column& c = ocol_[t];
  c.lo = q_lo;
  c.hi = q_hi;
  c.pos = out_buf_.size();
  out_buf_.resize(c.pos + off_[q_hi + 1] - off_[q_lo]);
  ++stamp_;
  const float* x = obs_ + static_cast<size_t>(t - 1) * set_.dim;
  for (int q = q_hi; q >= q_lo; --q) {
    const FlatModel& m = model(q);
    double* o = &out_buf_[c.pos + off_[q] - off_[q_lo]];
    o[0] = o[m.n_states - 1] = LZERO;
    for (int j = 2; j < m.n_states; ++j) o[j - 1] = state_prob(m.states[j - 2], x);
  }
}

// HTK's SetBeamTaper: models that cannot yet have been reached (or can no
// longer be finished) at each time, from the minimum durations.
static void beam_taper(const std::vector<int>& dur, int Q, int T, std::vector<int>& hi,
                       std::vector<int>& lo) {
  int q = 1, dq = dur[1], i = 0;
  for (int t = 1; t <= T; ++t) {
    while (i == dq) {
      i = 0;
      if (q < Q) q++, dq = dur[q];
      else dq = -1;
    }
    hi[t] = q;
    i++;
  }
  q = Q, dq = dur[Q], i = 0;
  for (int t = T; t >= 1; --t) {
    while (i == dq) {
      i = 0;
      if (q > 1) q--, dq = dur[q];
      else dq = -1;
    }
    lo[t] = q;
    i++;
  }
}

// The pruned backward pass (HTK's SetBeta). Returns false when the beam
// loses every path.
bool ForwardBackward::backward(double thresh) {
  const int Q = Q_, T = T_;
  beta_buf_.clear();
  out_buf_.clear();
  beam_taper(min_dur_, Q, T, q_hi_, q_lo_);
  // Column T.
  q_hi_[T] = Q;
  int endq = q_lo_[T];
  set_out_probs(T, Q, endq);
  auto open_column = [&](int t, int lo, int hi) {
    Column& c = bcol_[t];
    c.lo = lo;
    c.hi = hi;
    c.pos = beta_buf_.size();
    beta_buf_.resize(c.pos + off_[hi + 1] - off_[lo]);
  };
  open_column(T, endq, Q);
  double* bqt = nullptr;
  int lNq = 0;
  double a1N = 0.0;
  for (int q = Q; q >= endq; --q) {
    const FlatTrans& A = tr(q);
    const int N = A.n;
    bqt = beta(T, q);
    bqt[N - 1] = (q == Q) ? 0.0 : beta(T, q + 1)[lNq - 1] + a1N;
    for (int i = 2; i < N; ++i) bqt[i - 1] = A.a(i, N) + bqt[N - 1];
    double x = LZERO;
    for (int j = 2; j < N; ++j) {
      const double a = A.a(1, j), y = bqt[j - 1];
      if (a > LSMALL && y > LSMALL) x = log_add(x, a + out(T, q, j) + y);
    }
    bqt[0] = x;
    lNq = N;
    a1N = A.a(1, N);
  }
  // Columns T-1 .. 1.
  for (int t = T - 1; t >= 1; --t) {
    double gmax = LZERO;
    int startq = q_hi_[t + 1];
    endq = (q_lo_[t + 1] == 1) ? 1 : ((q_lo_[t] >= q_lo_[t + 1]) ? q_lo_[t] : q_lo_[t + 1] - 1);
    while (endq > 1 && min_dur_[endq - 1] == 0) endq--;
    set_out_probs(t, startq, endq);
    open_column(t, endq, startq);
    for (int q = startq; q >= endq; --q) {
      double lmax = LZERO;
      const FlatTrans& A = tr(q);
      const int N = A.n;
      bqt = beta(t, q);
      const bool have_next = has_beta(t + 1, q);
      const double* bqt1 = have_next ? beta(t + 1, q) : nullptr;
      const double* bq1t1 = (q < Q && has_beta(t + 1, q + 1)) ? beta(t + 1, q + 1) : nullptr;
      double bN = bq1t1 ? bq1t1[0] : LZERO;
      if (q < startq && a1N > LSMALL) bN = log_add(bN, beta(t, q + 1)[lNq - 1] + a1N);
      bqt[N - 1] = bN;
      for (int i = N - 1; i > 1; --i) {
        double x = A.a(i, N) + bN;
        if (have_next) {
          const double* o1 = out_row(t + 1, q);
          for (int k = A.succ_off[i]; k < A.succ_off[i + 1]; ++k) {
            const int j = A.succ[k].to;
            const double y = bqt1[j - 1];
            if (y > LSMALL) x = log_add(x, A.succ[k].a + o1[j - 1] + y);
          }
        }
        bqt[i - 1] = x;
        if (x > lmax) lmax = x;
        if (x > gmax) gmax = x;
      }
      double x = LZERO;
      for (int j = 2; j < N; ++j) {
        const double a = A.a(1, j), y = bqt[j - 1];
        if (a > LSMALL && y > LSMALL) x = log_add(x, a + out(t, q, j) + y);
      }
      bqt[0] = x;
      max_p_[q] = lmax;
      lNq = N;
      a1N = A.a(1, N);
    }
    while (gmax - max_p_[startq] > thresh) {
      --startq;
      if (startq < 1) raise(7323, "SetBeta: Beta prune failed sq < 1");
    }
    while (q_hi_[t] < startq) {
      --startq;
      if (startq < 1) raise(7323, "SetBeta: Beta prune failed on taper sq < 1");
    }
    q_hi_[t] = startq;
    while (gmax - max_p_[endq] > thresh) {
      ++endq;
      if (endq > startq) return false;
    }
    q_lo_[t] = endq;
  }
  pr_ = bqt[0];
  return pr_ > LSMALL;
}

bool ForwardBackward::run(const std::vector<int>& models, const float* obs,
                          const float* update_obs, int T, UttAccum& acc, Reporter& rep,
                          const std::string& data_name) {
  const int Q = static_cast<int>(models.size());
  Q_ = Q;
  T_ = T;
  obs_ = obs;
  update_obs_ = update_obs ? update_obs : obs;
  seq_.assign(1, 0);
  seq_.insert(seq_.end(), models.begin(), models.end());
  off_.assign(Q + 2, 0);
  min_dur_.assign(Q + 1, 0);
  int qt = 0, max_n = 0;
  for (int q = 1; q <= Q; ++q) {
    off_[q + 1] = off_[q] + model(q).n_states;
    min_dur_[q] = tr(q).min_dur;
    qt += min_dur_[q];
    max_n = std::max(max_n, model(q).n_states);
    if (q > 1 && min_dur_[q] == 0 && min_dur_[q - 1] == 0)
      raise(7332, "CreateInsts: Cannot have successive Tee models");
  }
  if (min_dur_[1] == 0 || min_dur_[Q] == 0)
    raise(7332, "CreateInsts: Cannot have Tee models at start or end of transcription");
  auto fail = [&](const char* why) {
    if (rep.tracing(1)) rep.print(why);
    rep.warning(7324, strf("StepBack: File %s - bad data or over pruning\n", data_name.c_str()));
    return false;
  };
  if (qt > T) {
    if (rep.tracing(1)) rep.printf(" Unable to traverse %d states in %d frames\n", qt, T);
    rep.warning(7324, strf("StepBack: File %s - bad data or over pruning\n", data_name.c_str()));
    return false;
  }
  q_lo_.assign(T + 1, 0);
  q_hi_.assign(T + 1, 0);
  bcol_.assign(T + 1, Column{});
  ocol_.assign(T + 1, Column{});
  max_p_.assign(Q + 2, LZERO);
  if (static_cast<int>(occt_.size()) < max_n + 1) occt_.assign(max_n + 1, 0.0);

  double thresh = prune_.init;
  for (;;) {
    if (backward(thresh)) break;
    thresh += prune_.inc;
    if (thresh > prune_.limit || prune_.inc == 0.0) return fail(" No path found in beta pass\n");
    if (rep.tracing(1)) rep.printf("Retrying Beta pass at %5.1f\n", thresh);
  }
  if (rep.tracing(1))
    rep.printf(" Utterance prob per frame = %e\n", pr_ / T + 0.5 * set_.input_log_det);

  acc.clear();
  forward(acc, rep);
  for (int q = 1; q <= Q; ++q) acc.add_example(seq_[q]);
  acc.log_prob = pr_;
  acc.jacobian = T * 0.5 * set_.input_log_det;
  acc.frames = T;
  return true;
}

// The largest alpha.beta of model q at time t (alpha_ holds column t),
// counting the exits of tee models before it (HTK's MaxModelProb).
double ForwardBackward::max_model_prob(int q, int t, int minq) const {
  double maxp = LZERO;
  if (q > 1) {
    int n1 = model(q - 1).n_states;
    maxp = has_beta(t, q - 1) ? alpha_[off_[q - 1] + n1 - 1] +
                                    beta(t, q - 1)[n1 - 1]
                              : LZERO;
    for (int qx = q - 1; qx > minq && tr(qx).a(1, n1) > LSMALL; --qx) {
      const int qx1 = qx - 1;
      n1 = model(qx1).n_states;
      const double x = has_beta(t, qx1) ? alpha_[off_[qx1] + n1 - 1] +
                                              beta(t, qx1)[n1 - 1]
                                        : LZERO;
      if (x > maxp) maxp = x;
    }
  }
  if (has_beta(t, q)) {
    const int n = model(q).n_states;
    const double* bq = beta(t, q);
    for (int i = 1; i < n; ++i) {
      const double x = alpha_[off_[q] + i - 1] + bq[i - 1];
      if (x > maxp) maxp = x;
    }
  }
  return maxp;
}

// The forward pass with accumulation (HTK's StepForward, InitAlpha,
// StepAlpha): the alpha beam starts from the beta beam and drops models
// whose alpha.beta is more than min_frwd below the total, as in HTK.
void ForwardBackward::forward(UttAccum& acc, Reporter& rep) {
  const int Q = Q_, T = T_;
  const size_t S = off_[Q + 1];
  alpha_.assign(S, LZERO);
  alpha1_.assign(S, LZERO);
  auto al = [&](std::vector<double>& col, int q) { return &col[off_[q]]; };
  // t = 1
  int start = 1, end = q_hi_[1];
  {
    double a1N = 0.0;
    for (int q = 1; q <= end; ++q) {
      const FlatTrans& A = tr(q);
      const int N = A.n;
      double* aq = al(alpha_, q);
      aq[0] = (q == 1) ? 0.0 : al(alpha_, q - 1)[0] + a1N;
      for (int j = 2; j < N; ++j) {
        const double a = A.a(1, j);
        aq[j - 1] = (a > LSMALL) ? aq[0] + a + out(1, q, j) : LZERO;
      }
      double x = LZERO;
      for (int i = 2; i < N; ++i) {
        const double a = A.a(i, N);
        if (a > LSMALL) x = log_add(x, aq[i - 1] + a);
      }
      aq[N - 1] = x;
      a1N = A.a(1, N);
    }
    for (size_t k = off_[end + 1]; k < S; ++k) alpha_[k] = LZERO;
  }
  for (int t = 1; t <= T; ++t) {
    if (t > 1) {
      int sq = q_lo_[t - 1];
      while (pr_ - max_model_prob(sq, t - 1, sq) > prune_.min_frwd) {
        ++sq;
        if (sq > q_hi_[t])
          raise(7390, strf("StepAlpha: Alpha prune failed sq(%d) > qHi(%d)", sq, q_hi_[t]));
      }
      if (sq < q_lo_[t]) sq = q_lo_[t];
      int eq = q_hi_[t - 1] < Q ? q_hi_[t - 1] + 1 : q_hi_[t - 1];
      while (pr_ - max_model_prob(eq, t - 1, sq) > prune_.min_frwd) {
        --eq;
        if (eq < sq) raise(7390, strf("StepAlpha: Alpha prune failed eq(%d) < sq(%d)", eq, sq));
      }
      while (eq < Q && min_dur_[eq] == 0) eq++;
      if (eq > q_hi_[t]) eq = q_hi_[t];
      std::swap(alpha_, alpha1_);
      for (size_t k = 0; k < static_cast<size_t>(off_[sq]); ++k) alpha_[k] = LZERO;
      int lNq, Nq = (sq == 1) ? 0 : model(sq - 1).n_states;
      double a1N = 0.0, x = LZERO;
      for (int q = sq; q <= eq; ++q) {
        lNq = Nq;
        const FlatTrans& A = tr(q);
        Nq = A.n;
        double* aq = al(alpha_, q);
        const double* laq = al(alpha1_, q);
        if (q == 1) {
          aq[0] = LZERO;
        } else {
          aq[0] = al(alpha1_, q - 1)[lNq - 1];
          if (q > sq && a1N > LSMALL) aq[0] = log_add(aq[0], al(alpha_, q - 1)[0] + a1N);
        }
        const double* o = out_row(t, q);
        for (int j = 2; j < Nq; ++j) {
          const double a = A.a(1, j);
          x = (a > LSMALL) ? a + aq[0] : LZERO;
          for (int k = A.pred_off[j]; k < A.pred_off[j + 1]; ++k) {
            const double y = laq[A.pred[k].from - 1];
            if (y > LSMALL) x = log_add(x, y + A.pred[k].a);
          }
          aq[j - 1] = x + o[j - 1];
        }
        x = LZERO;
        for (int i = 2; i < Nq; ++i) {
          const double a = A.a(i, Nq), y = aq[i - 1];
          if (a > LSMALL && y > LSMALL) x = log_add(x, y + a);
        }
        aq[Nq - 1] = x;
        a1N = A.a(1, Nq);
      }
      for (size_t k = off_[eq + 1]; k < S; ++k) alpha_[k] = LZERO;
      if (t == T && std::fabs((x - pr_) / T) > 0.001)
        rep.warning(7391, strf("StepAlpha: Forward/Backward Disagree %f/%f", x, pr_));
      start = sq;
      end = eq;
    }
    ++stamp_;  // component cache is per frame
    for (int q = start; q <= end; ++q) accumulate(t, q, acc);
  }
}

// Statistics of model instance q at time t (HTK's SetOcct, UpMixParms,
// UpTranParms).
void ForwardBackward::accumulate(int t, int q, UttAccum& acc) {
  const FlatModel& m = model(q);
  const FlatTrans& A = tr(q);
  const int N = A.n;
  const double pr = pr_;
  const double* aqt = &alpha_[off_[q]];
  const double* aqt1 = (t == 1) ? nullptr : &alpha1_[off_[q]];
  const double* bqt = beta(t, q);
  const double* bqt1 = (t < T_ && has_beta(t + 1, q)) ? beta(t + 1, q) : nullptr;
  const double* bq1t = (q < Q_ && has_beta(t, q + 1)) ? beta(t, q + 1) : nullptr;
  double* occt = occt_.data();
  for (int i = 1; i <= N; ++i) {
    double x = aqt[i - 1] + bqt[i - 1];
    if (i == 1 && bq1t && A.a(1, N) > LSMALL) x = log_add(x, aqt[0] + bq1t[0] + A.a(1, N));
    x -= pr;
    occt[i] = (x > MINEARG) ? std::exp(x) : 0.0;
  }
  if (flags_.means || flags_.vars || flags_.weights || (flags_.xform && sink_)) {
    t_ = t;
    const float* x = obs_ + static_cast<size_t>(t - 1) * set_.dim;
    const float* ot = update_obs_ + static_cast<size_t>(t - 1) * set_.dim;
    const int S = set_.n_streams();
    for (int j = 2; j < N; ++j) {
      double initx = LZERO;
      if (set_.max_mix > 1) {
        initx = A.a(1, j) + aqt[0];
        if (t > 1)
          for (int k = A.pred_off[j]; k < A.pred_off[j + 1]; ++k)
            initx = log_add(initx, aqt1[A.pred[k].from - 1] + A.pred[k].a);
        initx += bqt[j - 1] - pr;
      }
      const int first = set_.states[m.states[j - 2]].first_stream;
      const double occ = aqt[j - 1] + bqt[j - 1] - pr;
      if (S == 1) {
        accumulate_stream(first, initx, 0.0, occ, x, ot, acc);
        continue;
      }
      // The other streams' log densities, as HTK's Setotprob leaves them.
      float total = 0.0f;
      for (int k = 0; k < S; ++k) total += stream_prob(first + k, x);
      for (int k = 0; k < S; ++k)
        accumulate_stream(first + k, initx, static_cast<float>(total - stream_cache_[first + k]),
                          occ, x, ot, acc);
    }
  }
  if (flags_.trans) {
    double* ta = acc.block(A.acc);
    double* tocc = ta;          // occ[i-1], i = 1..N
    double* tran = ta + N;      // tran[(i-1)*N + (j-1)]
    for (int i = 1; i < N; ++i) tocc[i - 1] += occt[i];
    for (const FlatTrans::Arc& arc : A.all) {
      const int i = arc.from, j = arc.to;
      const double a = arc.a;
      double* ti = tran + (i - 1) * N;
      double x;
      bool use = true;
      if (i == 1 && j < N) x = aqt[0] + a + out(t, q, j) + bqt[j - 1] - pr;
      else if (i > 1 && j < N) {
        if (bqt1) x = aqt[i - 1] + a + out(t + 1, q, j) + bqt1[j - 1] - pr;
        else use = false, x = 0.0;
      } else if (i > 1) x = aqt[i - 1] + a + bqt[N - 1] - pr;
      else use = false, x = 0.0;
      if (use && x > MINEARG) ti[j - 1] += std::exp(x);
      if (i == 1 && j == N && bq1t) {  // tee transition
        const double xt = aqt[0] + a + bq1t[0] - pr;
        if (xt > MINEARG) ti[N - 1] += std::exp(xt);
      }
    }
  }
}

// One stream of a state at one frame (HTK's UpMixParms): initx is the log
// probability of entering the state at t (used with several components),
// other the log densities of the other streams, occ the state's log
// occupation; x the frame the models align, ot the one accumulated.
void ForwardBackward::accumulate_stream(int k, double initx, double other, double occ,
                                        const float* x, const float* ot, UttAccum& acc) {
  const FlatStream& st = set_.streams[k];
  double* wacc = acc.block(st.acc);
  const bool mmix = st.n_comp > 1;
  if (mmix && comp_stamp_[k] != stamp_) {
    comp_stamp_[k] = stamp_;
    for (int c = 0; c < st.n_comp; ++c) {
      const MixComp& mc = set_.comps[st.first_comp + c];
      comp_cache_[st.first_comp + c] = mc.log_weight > LMINMIX ? gauss_prob(mc.gauss, x) : LZERO;
    }
  }
  double ste_sum = 0.0;
  for (int c = 0; c < st.n_comp; ++c) {
    const MixComp& mc = set_.comps[st.first_comp + c];
    if (!(mc.log_weight > LMINMIX)) continue;
    const double lx = mmix ? initx + mc.log_weight + comp_cache_[st.first_comp + c] + other : occ;
    if (!(-lx < prune_.min_frwd)) continue;
    const double lr = std::exp(lx);
    ste_sum += lr;
    if (flags_.weights) wacc[1 + c] += lr;
    if (flags_.means || flags_.vars) accumulate_gaussian(mc.gauss, lr, ot, acc);
    if (flags_.xform && sink_)
      sink_->add(mc.gauss, t_, lr, ot + set_.soffset[set_.gauss_stream[mc.gauss]]);
  }
  wacc[0] += ste_sum;
}

// A Gaussian's mean and covariance statistics: sums of lr * (o - mean) and
// lr * (o - mean)^2 (a full covariance: the lower triangle of the outer
// product), around the current mean as HTK.
void ForwardBackward::accumulate_gaussian(int g, double lr, const float* ot,
                                          UttAccum& acc) const {
  const int k = set_.gauss_stream[g];
  const float* o = ot + set_.soffset[k];
  const int w = set_.swidth[k];
  const double* mean = &set_.mean[set_.gauss_mean_off[g]];
  const bool full = set_.var_vecs[set_.gauss_var[g]].full;
  double* mu = nullptr;
  if (flags_.means) {
    double* ma = acc.block(acc.layout().mean_block(set_.gauss_mean[g]));
    ma[0] += lr;
    mu = ma + 1;
  }
  double* v = nullptr;
  if (flags_.vars) {
    double* va = acc.block(acc.layout().var_block(set_.gauss_var[g]));
    va[0] += lr;
    v = va + 1;
  }
  for (int d = 0; d < w; ++d) {
    const double z = o[d] - mean[d], zl = z * lr;
    if (mu) mu[d] += zl;
    if (!v) continue;
    if (!full) {
      v[d] += z * zl;
      continue;
    }
    double* row = v + d * (d + 1) / 2;
    for (int e = 0; e <= d; ++e) row[e] += (o[e] - mean[e]) * zl;
  }
}

}  // namespace ghtk::fb
