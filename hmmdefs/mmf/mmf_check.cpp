// Consistency checks of a loaded set (HTK CheckHSet and below).
#include <cmath>
#include <unordered_set>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

struct Checker {
  const HmmOptions& opts;
  bool tied;   // the pools' Gaussians are checked once, as HTK's CheckTMRecs
  std::unordered_set<const void*> seen;

  void mix(const std::string& name, MixPdf& mp, int state, int stream, int m) {
    int width = opts.swidth[stream - 1];
    std::string where = strf("%s: state %d, stream %d, mixture %d", name.c_str(), state, stream, m);
    if (!mp.mean || mp.mean->size() != width)
      raise(7030, strf("CheckMix: mean of %s has size %d, stream width is %d", where.c_str(),
                       mp.mean ? mp.mean->size() : 0, width));
    for (int k = 0; k < width; ++k)
      if (!std::isfinite(mp.mean->v[k]))
        raise(7030, strf("CheckMix: mean %d of %s is not a number (%e)", k + 1, where.c_str(), mp.mean->v[k]));
    switch (mp.ckind) {
      case CovKind::Diag:
      case CovKind::InvDiag:
        if (!mp.var || mp.var->size() != width)
          raise(7030, strf("CheckMix: variance of %s has size %d, stream width is %d", where.c_str(),
                           mp.var ? mp.var->size() : 0, width));
        // HTK accepts these and then computes with a meaningless gConst.
        for (int k = 0; k < width; ++k)
          if (!(mp.var->v[k] > 0.0f) || !std::isfinite(mp.var->v[k]))
            raise(7030, strf("CheckMix: variance %d of %s is not positive (%e)", k + 1, where.c_str(),
                             mp.var->v[k]));
        break;
      case CovKind::Full:
      case CovKind::LLT:
        if (!mp.inv || mp.inv->n != width)
          raise(7030, strf("CheckMix: covariance of %s has size %d, stream width is %d", where.c_str(),
                           mp.inv ? mp.inv->n : 0, width));
        break;
      default:
        raise(7030, "CheckMix: unsupported covariance kind in " + where);
    }
    if (mp.gconst == static_cast<float>(LZERO)) fix_gconst(mp);
  }

  void stream(const std::string& name, StreamElem& se, int state, int s) {
    double sum = 0.0;
    for (short d : se.dprob) sum += std::exp(static_cast<float>(d) / DLOGSCALE);
    for (int m = 0; m < se.num_mix(); ++m) {
      MixtureElem& me = se.mix[m];
      sum += me.weight;
      if (me.weight > MINMIX && !tied && seen.insert(me.pdf.get()).second) mix(name, *me.pdf, state, s, m + 1);
    }
    if (!(sum >= 0.99 && sum <= 1.01))  // also catches NaN
      raise(7031, strf("CheckStream: %s: Mix weights sum %e for stream %d, state %d", name.c_str(), sum, s, state));
  }

  void state(const std::string& name, StateInfo& si, int i) {
    int nstreams = opts.num_streams();
    if (static_cast<int>(si.streams.size()) != nstreams)
      raise(7030, strf("CheckState: %s: state %d has %d streams, the set has %d", name.c_str(), i,
                       static_cast<int>(si.streams.size()), nstreams));
    for (int s = 1; s <= nstreams; ++s) {
      if (si.streams[s - 1].num_components() == 0)
        raise(7030, strf("CheckState: %s: Stream %d missing in state %d", name.c_str(), s, i));
      stream(name, si.streams[s - 1], i, s);
    }
    if (nstreams > 1 && !si.weights)
      raise(7030, strf("CheckState: %s: Stream weights missing in state %d", name.c_str(), i));
  }

  void hmm(HmmDef& h) {
    if (h.num_states == 0) raise(7030, "CheckHMM: " + h.name + " has no definition");
    for (int i = 1; i + 1 < h.num_states; ++i) {
      StateInfo* si = h.states[i].get();
      if (!si) raise(7030, strf("CheckHMM: %s: state %d has NULL info", h.name.c_str(), i + 1));
      if (seen.insert(si).second) state(h.name, *si, i + 1);
    }
  }
};

void check_tied_pools(const HmmSet& hs, Checker& c) {
  for (int s = 1; s <= hs.opts.num_streams(); ++s) {
    if (static_cast<size_t>(s) > hs.tied_pools.size() || hs.tied_pools[s - 1].name.empty())
      raise(7030, strf("CheckTMRecs: no mix id set in stream %d", s));
    const TiedPool& pool = hs.tied_pools[s - 1];
    for (size_t m = 0; m < pool.mixes.size(); ++m) c.mix("TMRec", *pool.mixes[m], 0, s, static_cast<int>(m) + 1);
  }
}

// A discrete stream is one VQ symbol unless the data carry the vectors (_V).
void check_discrete(const HmmOptions& o) {
  for (int s = 1; s <= o.num_streams(); ++s)
    if (o.swidth[s - 1] != 1 && !(o.parm_kind & HASVQ))
      raise(7030, strf("CheckDiscrete: stream width not equal to 1 in discrete stream %d ", s));
}

}  // namespace

void check_hmm_set(HmmSet& hs) {
  int sum = 0;
  for (int w : hs.opts.swidth) sum += w;
  if (sum != hs.opts.vec_size)
    raise(7030, strf("CheckHSet: stream widths add up to %d, vector size is %d", sum, hs.opts.vec_size));
  Checker c{hs.opts, hs.kind == HSetKind::Tied, {}};
  for (HmmDef* h : hs.physical_hmms()) c.hmm(*h);
  if (hs.kind == HSetKind::Tied) check_tied_pools(hs, c);
  if (hs.kind == HSetKind::Discrete) check_discrete(hs.opts);
  // Variance macros no Gaussian uses (the varFloorN floors) are read on
  // trust by HTK; a negative or non-numeric one is a damaged file. (Zero is
  // a valid floor: a dimension without variance.)
  for (const MacroEntry* m : hs.table_order()) {
    if (m->type != 'v' || !m->vec) continue;
    for (int k = 0; k < m->vec->size(); ++k)
      if (!(m->vec->v[k] >= 0.0f) || !std::isfinite(m->vec->v[k]))
        raise(7030, strf("CheckHSet: variance %d of macro ~v \"%s\" is negative or not a number (%e)",
                         k + 1, m->name.c_str(), m->vec->v[k]));
  }
}

}  // namespace ghtk
