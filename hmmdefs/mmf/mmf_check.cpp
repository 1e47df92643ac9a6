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
    for (int m = 0; m < se.num_mix(); ++m) {
      MixtureElem& me = se.mix[m];
      sum += me.weight;
      if (me.weight > MINMIX && seen.insert(me.pdf.get()).second) mix(name, *me.pdf, state, s, m + 1);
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
      if (si.streams[s - 1].mix.empty())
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

}  // namespace

void check_hmm_set(HmmSet& hs) {
  int sum = 0;
  for (int w : hs.opts.swidth) sum += w;
  if (sum != hs.opts.vec_size)
    raise(7030, strf("CheckHSet: stream widths add up to %d, vector size is %d", sum, hs.opts.vec_size));
  Checker c{hs.opts, {}};
  for (HmmDef* h : hs.physical_hmms()) c.hmm(*h);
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
