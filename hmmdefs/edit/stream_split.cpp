#include "hmmdefs/edit/stream_split.h"

#include <memory>
#include <unordered_set>

#include "hmmdefs/edit/edit_trace.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {
namespace {

constexpr int T_SIZ = 0x0080;

// The parts of a stream within the whole vector: a slice [first, first+n)
// or (energies) the listed positions.
std::vector<int> positions(int first, int n) {
  std::vector<int> p;
  for (int k = 0; k < n; ++k) p.push_back(first + k);
  return p;
}

VecPtr pick(const ParamVec& v, const std::vector<int>& pos) {
  auto w = std::make_shared<ParamVec>();
  for (int k : pos) w->v.push_back(v.v[k]);
  return w;
}

TriMatPtr pick(const TriMat& m, const std::vector<int>& pos) {
  auto w = std::make_shared<TriMat>();
  w->n = static_cast<int>(pos.size());
  w->v.assign(static_cast<size_t>(w->n) * (w->n + 1) / 2, 0.0f);
  for (int i = 0; i < w->n; ++i)
    for (int j = 0; j <= i; ++j) w->at(i, j) = m.at(pos[i], pos[j]);
  return w;
}

// Each stream's positions in the old vector (HTK's next and epos).
std::vector<std::vector<int>> stream_positions(const std::vector<int>& widths, bool simple,
                                               bool has_n) {
  std::vector<std::vector<int>> out;
  std::vector<int> epos;
  const int S = static_cast<int>(widths.size());
  int next = 0;
  for (int s = 0; s < S; ++s) {
    out.push_back(simple || s + 1 < S ? positions(next, widths[s]) : epos);
    next += widths[s];
    if (!simple && !(has_n && s == 0)) epos.push_back(next++);
  }
  return out;
}

// HTK's ResizeSVector: cut in place, or padded with pad. A macro that
// grows is swapped for a new one (SwapMacro) which HTK then purges as
// unused: the vector stays shared but is written out in full; the
// variance floor keeps its macro (as a new entry).
void resize(HmmSet& hs, char type, ParamVec& v, int n, float pad, Reporter& rep) {
  if (v.size() >= n) {
    v.v.resize(n);
    return;
  }
  v.v.resize(n, pad);
  if (v.macro.empty()) return;
  if (rep.tracing(T_MAC | T_DET)) rep.printf("   Swapping Macro %s to resized vector", v.macro.c_str());
  MacroEntry* m = hs.find_macro(type, v.macro);
  VecPtr vec = m->vec;
  hs.delete_macro(*m);
  if (starts_with(v.macro, "varFloor")) hs.add_macro(type, v.macro, hs.edit_fidx).vec = vec;
  else v.macro.clear();
}

}  // namespace

std::vector<int> standard_stream_widths(const HmmSet& hs, int S, bool* simple) {
  const ParmKind pk = hs.opts.parm_kind;
  const int V = hs.opts.vec_size;
  const bool has_n = pk & HASNULLE, has_d = pk & HASDELTA, has_a = pk & HASACCS;
  bool has_e = pk & HASENERGY;
  const bool has_0 = pk & HASZEROC;
  if (has_e && has_0) raise(2641, "SplitStreamCommand: Source data cant have _0 and _E");
  has_e = has_e || has_0;
  if (!has_d && !has_e) raise(2641, "SplitStreamCommand: Source data must have _D or _E");
  std::vector<int> w(S);
  if (S == 2) {
    if (has_a) raise(2641, "SplitStreamCommand: need 3 streams min when _A");
    if (has_d) w[0] = V / 2, w[1] = V - w[0];
    else w[0] = V - 1, w[1] = 1;
  } else if (S == 3) {
    if (!has_d) raise(2641, "SplitStreamCommand: Source data must have _D");
    if (!has_e && !has_a) raise(2641, "SplitStreamCommand: Source data must have _E or _A");
    if (has_a) {
      w[0] = V / 3;
      w[1] = w[2] = (V - w[0]) / 2;
    } else {
      const int ewidth = has_n ? 1 : 2;
      w[0] = w[1] = (V - ewidth) / 2;
      w[2] = ewidth;
    }
  } else if (S == 4) {
    if (!(has_e && has_a)) raise(2641, "SplitStreamCommand: Source data must have _E and _A");
    const int ewidth = has_n ? 2 : 3;
    w[0] = w[1] = w[2] = (V - ewidth) / 3;
    w[3] = ewidth;
  } else {
    raise(2641, strf("SplitStreamCommand: cant manage %d streams", S));
  }
  *simple = !has_e || w[S - 1] < 2 || S == 2 || (has_a && S == 3);
  return w;
}

int split_streams(HmmSet& hs, const std::vector<int>& widths, bool simple, Reporter& rep) {
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(2640, "SplitStreamsCommand: Only implemented for continuous");
  if (hs.opts.num_streams() != 1) raise(2640, "SplitStreamCommand: Cannot split multiple streams");
  int sum = 0;
  for (int w : widths) sum += w;
  const int S = static_cast<int>(widths.size());
  const std::vector<std::vector<int>> pos = stream_positions(widths, simple, hs.opts.parm_kind & HASNULLE);
  ParamVec* vfloor = nullptr;
  if (MacroEntry* m = hs.find_macro('v', "varFloor1")) vfloor = m->vec.get();
  hs.opts.swidth = widths;
  if (sum != hs.opts.vec_size)
    raise(2630, strf("SplitStreamCommand: Sum of stream widths = %d, vecSize=%d", sum, hs.opts.vec_size));
  int nedit = 0;
  const HmmDef* last = nullptr;
  std::unordered_set<const StateInfo*> seen;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      StateInfo& si = *h->states[i];
      if (!seen.insert(&si).second) continue;
      const StreamElem old = si.streams[0];
      si.streams.assign(S, StreamElem{});
      for (int s = 0; s < S; ++s) {
        const bool slice = simple || s + 1 < S;
        for (const MixtureElem& me : old.mix) {
          if (nedit == 0 && slice && rep.tracing(T_SIZ | T_IND))
            rep.printf("  Slicing  at stream %d, [%d->%d]\n", s + 1, pos[s].front() + 1, pos[s].back() + 1);
          if (nedit == 0 && !slice && rep.tracing(T_SIZ | T_DET))
            rep.printf("  Chopping at stream %d, [%d,%d,%d]\n", s + 1, pos[s][0] + 1, pos[s][1] + 1,
                       pos[s].size() > 2 ? pos[s][2] + 1 : 0);
          const MixPdf& op = *me.pdf;
          if (!op.macro.empty()) raise(2640, "SplitStreams: MixPDF is shared");
          if (!op.mean->macro.empty()) raise(2640, "SplitStreams: Mean is shared");
          auto mp = std::make_shared<MixPdf>();
          mp->ckind = op.ckind;
          mp->mean = pick(*op.mean, pos[s]);
          if (op.ckind == CovKind::Diag) {
            if (!op.var->macro.empty()) raise(2640, "SplitStreams: variance is shared");
            mp->var = pick(*op.var, pos[s]);
          } else if (op.ckind == CovKind::Full || op.ckind == CovKind::LLT) {
            if (!op.inv->macro.empty()) raise(2640, "SplitStreams: covariance is shared");
            mp->inv = pick(*op.inv, pos[s]);
          } else {
            raise(2640, "SplitStreams: not implemented for this covariance kind");
          }
          si.streams[s].mix.push_back({me.weight, mp});
        }
      }
      si.weights = std::make_shared<ParamVec>();
      si.weights->v.assign(S, 1.0f);
      if (rep.tracing(T_SIZ | T_DET)) {
        if (nedit == 0) rep.print(" For model.state["), last = nullptr;
        if (last != h) rep.printf("]\n  %12s.state%c", h->name.c_str(), '['), last = h;
        else rep.print(",");
        rep.printf("%d", i + 1);
      }
      ++nedit;
    }
  if (rep.tracing(T_SIZ | T_DET)) rep.print("]\n");
  if (vfloor) {
    if (rep.tracing(T_SIZ | T_DET | T_MAC)) rep.print(" For varFloor\n");
    const ParamVec whole = *vfloor;
    hs.delete_macro(*hs.find_macro('v', "varFloor1"));
    for (int s = 0; s < S; ++s) {
      const std::string name = strf("varFloor%d", s + 1);
      VecPtr v = pick(whole, pos[s]);
      v->macro = name;
      hs.add_macro('v', name, hs.edit_fidx).vec = v;
      if (rep.tracing(T_DET | T_MAC))
        rep.printf("   varFloor Macro: ~m:%s created [%d]\n", name.c_str(), widths[s]);
    }
  }
  return nedit;
}

int set_stream_width(HmmSet& hs, int s, int n, Reporter& rep) {
  if (hs.kind == HSetKind::Discrete)
    raise(2640, "SetStreamWidthCommand: Can only resize continuous and tied systems");
  int nedit = 0;
  const HmmDef* last = nullptr;
  std::unordered_set<const MixPdf*> seen;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      if (s > static_cast<int>(h->states[i]->streams.size())) continue;
      for (MixtureElem& me : h->states[i]->streams[s - 1].mix) {
        MixPdf& mp = *me.pdf;
        if (!seen.insert(&mp).second) continue;
        resize(hs, 'u', *mp.mean, n, 0.0f, rep);
        if (mp.ckind == CovKind::Full)
          raise(7399, "SetStreamWidthCommand: resizing full covariances is not supported");
        if (mp.ckind != CovKind::Diag)
          raise(2640, "SetStreamWidthCommand: Can only resize DIAGC or FULLC");
        resize(hs, 'v', *mp.var, n, 1.0f, rep);
        if (rep.tracing(T_SIZ | T_DET)) {
          if (nedit == 0) rep.print(" For model.state["), last = nullptr;
          if (last != h) rep.printf("]\n  %12s.state[", h->name.c_str()), last = h;
          else rep.print(",");
          rep.printf("%d", i + 1);
        }
        ++nedit;
      }
    }
  if (rep.tracing(T_SIZ | T_DET)) rep.print("]\n");
  if (MacroEntry* f = hs.find_macro('v', strf("varFloor%d", s))) {
    if (rep.tracing(T_BID)) rep.print(" Resizing varFloor\n");
    resize(hs, 'v', *f->vec, n, 0.0f, rep);
  }
  if (s <= hs.opts.num_streams()) {
    hs.opts.swidth[s - 1] = n;
    hs.opts.vec_size = 0;
    for (int w : hs.opts.swidth) hs.opts.vec_size += w;
  }
  return nedit;
}

}  // namespace ghtk
