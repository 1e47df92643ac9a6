// Writing HMM definitions exactly as HTK's HModel does (PutHMMDef and
// friends): text numbers as " %e", binary as big-endian (or natural order)
// after ':'+symbol keywords, macros referenced by name.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/mmf/mmf_emitter.h"
#include "hmmdefs/mmf/mmf_lexer.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

class Writer : public MmfEmitter {
 public:
  Writer(const HmmSet& hs, bool binary, const MmfConfig& cfg)
      : MmfEmitter(binary, cfg.natural_write_order), hs_(hs), save_xform_(cfg.save_input_xform) {}

  void options();
  // Each put_* writes a reference `~x "name"` for a macro, else the body;
  // in_macro writes the macro's definition (header and body).
  void vec(char type, Sym kw, const ParamVec& v, bool in_macro);
  void tri(char type, Sym kw, const TriMat& m, bool in_macro);
  void mix_pdf(const MixPdf& mp, bool in_macro);
  void state(const StateInfo& si, bool in_macro);
  void trans(const TransMat& t, bool in_macro);
  void tied_weights(const std::string& pool, const StreamElem& st);
  void discrete_weights(const std::vector<short>& d);
  void hmm(const HmmDef& h);
  void input_xform(const InputXForm& xf, bool in_macro);

 private:
  bool header(char type, const std::string& macro, bool in_macro) {
    if (!macro.empty() || in_macro) macro_header(type, macro);
    return macro.empty() || in_macro;
  }
  const HmmSet& hs_;
  bool save_xform_;
};

void Writer::options() {
  const HmmOptions& o = hs_.opts;
  if (!o.hmm_set_id.empty()) {
    sym(Sym::HmmSetId);
    out += " " + o.hmm_set_id + "\n";
  }
  sym(Sym::StreamInfo);
  num(static_cast<short>(o.num_streams()));
  for (int w : o.swidth) num(static_cast<short>(w));
  nl();
  sym(Sym::VecSize);
  num(static_cast<short>(o.vec_size));
  sym(static_cast<Sym>(static_cast<int>(Sym::NullD) + static_cast<int>(o.dur_kind)));
  out += "<" + kind_to_string(o.parm_kind) + ">";
  if (o.cov_kind != CovKind::Null) out += std::string("<") + cov_kind_name(o.cov_kind) + ">";
  nl();
  if (save_xform_ && hs_.input_xform) {
    sym(Sym::InputXForm);
    input_xform(*hs_.input_xform, false);
  }
}

// HTK PutInputXForm: the mask and kind are text even in binary files.
void Writer::input_xform(const InputXForm& xf, bool in_macro) {
  if (xf.nuse > 0 || in_macro) macro_header('j', xf.macro);
  if (xf.nuse > 0 && !in_macro) return;
  sym(Sym::MmfIdMask);
  out += " " + xf.mmf_id_mask + " ";
  out += "<" + kind_to_string(xf.pkind) + ">";
  if (xf.pre_qual) sym(Sym::PreQual);
  nl();
  sym(Sym::LinXForm);
  lin_xform(xf.xform);
}

void Writer::vec(char type, Sym kw, const ParamVec& v, bool in_macro) {
  if (!header(type, v.macro, in_macro)) return;
  sym(kw);
  num(static_cast<short>(v.size()));
  nl();
  floats(v.v.data(), v.size());
}

void Writer::tri(char type, Sym kw, const TriMat& m, bool in_macro) {
  if (!header(type, m.macro, in_macro)) return;
  sym(kw);
  num(static_cast<short>(m.n));
  nl();
  for (int j = 0; j < m.n; ++j) {
    for (int i = j; i < m.n; ++i) num(m.at(i, j));
    nl();
  }
}

void Writer::mix_pdf(const MixPdf& mp, bool in_macro) {
  if (!header('m', mp.macro, in_macro)) return;
  vec('u', Sym::Mean, *mp.mean, false);
  switch (mp.ckind) {
    case CovKind::Diag: vec('v', Sym::Variance, *mp.var, false); break;
    case CovKind::Full: tri('i', Sym::InvCovar, *mp.inv, false); break;
    case CovKind::LLT: tri('c', Sym::LltCovar, *mp.inv, false); break;
    case CovKind::InvDiag: raise(7021, "PutMixPDF: Cannot output INVDIAGC covariance");
    default: raise(7033, "PutMixPDF: bad ckind");
  }
  if (mp.gconst != static_cast<float>(LZERO)) {
    sym(Sym::GConst);
    num(mp.gconst);
    nl();
  }
}

void Writer::state(const StateInfo& si, bool in_macro) {
  if (!header('s', si.macro, in_macro)) return;
  int nstreams = static_cast<int>(si.streams.size());
  bool need_nm = false;
  for (const auto& st : si.streams) need_nm = need_nm || st.num_components() > 1;
  if (need_nm) {
    sym(Sym::NumMixes);
    for (const auto& st : si.streams) num(static_cast<short>(st.num_components()));
    nl();
  }
  if (si.weights) vec('w', Sym::SWeights, *si.weights, false);
  for (int s = 0; s < nstreams; ++s) {
    if (nstreams > 1) {
      sym(Sym::Stream);
      num(static_cast<short>(s + 1));
      nl();
    }
    const StreamElem& st = si.streams[s];
    if (hs_.kind == HSetKind::Tied) {
      tied_weights(hs_.tied_pools[s].name, st);
      continue;
    }
    if (hs_.kind == HSetKind::Discrete) {
      discrete_weights(st.dprob);
      continue;
    }
    for (int m = 0; m < st.num_mix(); ++m) {
      const MixtureElem& me = st.mix[m];
      if (!(me.weight > MINMIX)) continue;  // HTK drops unused components
      if (st.num_mix() > 1) {
        sym(Sym::Mixture);
        num(static_cast<short>(m + 1));
        num(me.weight);
        nl();
      }
      mix_pdf(*me.pdf, false);
    }
  }
  if (hs_.opts.dur_kind != DurKind::Null && si.dur) vec('d', Sym::Duration, *si.dur, false);
}

// Runs of equal values (at most 256) as one value and a repeat count.
template <typename T>
static std::vector<std::pair<T, int>> runs_of(const std::vector<T>& v) {
  std::vector<std::pair<T, int>> r;
  for (const T& x : v) {
    if (!r.empty() && r.back().first == x && r.back().second < 256)
      ++r.back().second;
    else
      r.emplace_back(x, 1);
  }
  return r;
}

// <TMix> NAME and the weights on one text line, "w*n" for runs; binary
// runs as w - 2 and a count byte.
void Writer::tied_weights(const std::string& pool, const StreamElem& st) {
  sym(Sym::TMix);
  out += " " + rewrite_string(pool, '"');
  nl();
  std::vector<float> w;
  for (const MixtureElem& me : st.mix) w.push_back(me.weight);
  for (const auto& [x, n] : runs_of(w)) {
    if (bin_ && n > 1) {
      num(static_cast<float>(x - 2.0f));
      out += static_cast<char>(n);  // a run of 256 writes 0, as HTK's fputc
      continue;
    }
    num(x);
    if (n > 1) out += strf("*%d", n);
  }
  nl();
}

// <DProb>: nine values a text line, "d*n" for runs; binary runs with the
// short's top bit set and a count byte.
void Writer::discrete_weights(const std::vector<short>& d) {
  sym(Sym::DProb);
  nl();
  int on_line = 0;
  for (const auto& [x, n] : runs_of(d)) {
    if (bin_) {
      num(static_cast<short>(n > 1 ? (x | 0100000) : x));
      if (n > 1) out += static_cast<char>(n);
      continue;
    }
    out += strf(" %d", x);
    if (n > 1) out += strf("*%d", n);
    if (++on_line > 8) {
      out += '\n';
      on_line = 0;
    }
  }
  if (!bin_ && on_line > 0) out += '\n';
}

void Writer::trans(const TransMat& t, bool in_macro) {
  if (!header('t', t.macro, in_macro)) return;
  int n = t.n;
  sym(Sym::TransP);
  num(static_cast<short>(n));
  nl();
  // Back to probabilities, each row renormalised in float as HTK does.
  std::vector<float> row(n);
  for (int i = 0; i < n; ++i) {
    if (i == n - 1) {
      std::fill(row.begin(), row.end(), 0.0f);
    } else {
      float sum = 0.0f;
      for (int j = 0; j < n; ++j) {
        float l = t.logp[i * n + j];
        row[j] = l < LSMALL ? 0.0f : static_cast<float>(std::exp(static_cast<double>(l)));
        sum += row[j];
      }
      if (sum == 0.0f) raise(7031, strf("PutTransMat: Row %d of transition mat is all zero", i + 1));
      if (!(sum >= 0.99f && sum <= 1.01f))
        raise(7031, strf("PutTransMat: Row %d of transition mat sum = %f", i + 1, sum));
      for (float& p : row) p /= sum;
    }
    floats(row.data(), n);
  }
}

void Writer::hmm(const HmmDef& h) {
  if (h.num_states == 0 || !h.trans) raise(7030, "PutHMMDef: model " + h.name + " has no definition");
  macro_header('h', h.name);
  sym(Sym::BeginHmm);
  nl();
  sym(Sym::NumStates);
  num(static_cast<short>(h.num_states));
  nl();
  for (int i = 1; i + 1 < h.num_states; ++i) {
    sym(Sym::State);
    num(static_cast<short>(i + 1));
    nl();
    state(*h.states[i], false);
  }
  trans(*h.trans, false);
  if (hs_.opts.dur_kind != DurKind::Null && h.dur) vec('d', Sym::Duration, *h.dur, false);
  sym(Sym::EndHmm);
  nl();
}

}  // namespace

// The ~j macros MMF fidx holds (the first MMF also those read from their
// own files), in HTK's table order: by hash bucket, newest first.
static std::vector<const InputXForm*> input_xforms_of(const HmmSet& hs, int fidx) {
  std::vector<std::pair<uint32_t, size_t>> keys;
  const auto& all = hs.input_xform_macros;
  for (size_t i = 0; i < all.size(); ++i)
    if (all[i]->nuse > 0 && (all[i]->fidx == fidx || (fidx == 1 && all[i]->fidx < 0)))
      keys.emplace_back(macro_hash(all[i]->macro), all.size() - i);
  std::sort(keys.begin(), keys.end());
  std::vector<const InputXForm*> out;
  for (const auto& k : keys) out.push_back(all[all.size() - k.second].get());
  return out;
}

std::string format_mmf(const HmmSet& hs, int fidx, bool binary, const MmfConfig& cfg) {
  Writer w(hs, binary, cfg);
  if (cfg.save_input_xform)
    for (const InputXForm* x : input_xforms_of(hs, fidx)) w.input_xform(*x, true);
  w.out += "~o\n";
  w.options();
  std::vector<const MacroEntry*> order = hs.table_order();
  for (const MacroEntry* m : order) {  // atomic macros first, in table order
    if (m->fidx != fidx) continue;
    switch (m->type) {
      case 'u': w.vec('u', Sym::Mean, *m->vec, true); break;
      case 'v': w.vec('v', Sym::Variance, *m->vec, true); break;
      case 'i': w.tri('i', Sym::InvCovar, *m->tri, true); break;
      case 'c': w.tri('c', Sym::LltCovar, *m->tri, true); break;
      case 'w': w.vec('w', Sym::SWeights, *m->vec, true); break;
      case 'd': w.vec('d', Sym::Duration, *m->vec, true); break;
      case 't': w.trans(*m->trans, true); break;
      default: break;
    }
  }
  for (const MacroEntry* m : order)
    if (m->fidx == fidx && m->type == 'm') w.mix_pdf(*m->mix, true);
  for (const MacroEntry* m : order)
    if (m->fidx == fidx && m->type == 's') w.state(*m->state, true);
  for (const MacroEntry* m : order)
    if (m->fidx == fidx && m->type == 'h') w.hmm(*m->hmm);
  return w.out;
}

std::string format_hmm_file(const HmmSet& hs, const HmmDef& hmm, bool binary, const MmfConfig& cfg) {
  Writer w(hs, binary, cfg);
  if (cfg.save_glob_opts) {
    w.out += "~o\n";
    w.options();
  }
  w.hmm(hmm);
  return w.out;
}

}  // namespace ghtk
