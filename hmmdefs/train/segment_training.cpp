#include "hmmdefs/train/segment_training.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/parm/parmkind.h"
#include "htkio/base/strings.h"

namespace ghtk {

unsigned parse_init_update_flags(const std::string& s, int code) {
  unsigned f = 0;
  for (char c : s) {
    switch (c) {
      case 'm': f |= UpMeans; break;
      case 'v': f |= UpVars; break;
      case 'w': f |= UpMixes; break;
      case 't': f |= UpTrans; break;
      default: raise(code, strf("SetuFlags: Unknown update flag %c", c));
    }
  }
  return f;
}

std::vector<std::vector<float>> variance_floors(const HmmSet& hs, float min_var) {
  std::vector<std::vector<float>> floors;
  for (int s = 1; s <= hs.opts.num_streams(); ++s) {
    const int width = hs.opts.swidth[s - 1];
    if (const ParamVec* v = hs.var_floor(s)) {
      if (v->size() != width)
        raise(7023, strf("SetVFloor: Macro varFloor%d has vector size %d, should be %d", s,
                         v->size(), width));
      floors.push_back(v->v);
    } else {
      floors.emplace_back(width, min_var);
    }
  }
  return floors;
}

std::unordered_map<const void*, int> variance_uses(const HmmSet& hs) {
  std::unordered_map<const void*, int> uses;
  std::unordered_set<const MixPdf*> seen;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (const StreamElem& se : h->state(i).streams)
        for (const MixtureElem& me : se.mix)
          if (cov_key(*me.pdf) && seen.insert(me.pdf.get()).second) ++uses[cov_key(*me.pdf)];
  return uses;
}

std::string hmm_profile(const HmmSet& hs, const HmmDef& hmm) {
  const int N = hmm.num_states;
  // A state written inline is used by no macro reference (HTK nUse 0).
  std::unordered_map<const StateInfo*, int> state_uses;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      if (!h->state(i).macro.empty()) ++state_uses[&h->state(i)];
  std::string out = " States   : ";
  for (int i = 2; i < N; ++i) out += strf("%3d", i);
  out += " (width)\n";
  for (int s = 1; s <= hs.opts.num_streams(); ++s) {
    out += strf(" Mixes  s%d: ", s);
    for (int i = 1; i + 1 < N; ++i) out += strf("%3d", hmm.state(i).streams[s - 1].num_mix());
    out += strf(" ( %2d  )\n", hs.opts.swidth[s - 1]);
    out += " Num Using: ";
    for (int i = 1; i + 1 < N; ++i) {
      auto it = state_uses.find(&hmm.state(i));
      out += strf("%3d", it == state_uses.end() ? 0 : it->second);
    }
    out += "\n";
  }
  out += strf(" Parm Kind:  %s\n", kind_to_string(hs.opts.parm_kind).c_str());
  out += strf(" Number of owners = %d\n", hmm.nuse > 0 ? hmm.nuse : 1);
  return out;
}

ModelAccs::ModelAccs(HmmDef& hmm, const std::vector<int>& swidth) {
  const int N = hmm.num_states;
  for (int j = 1; j + 1 < N; ++j)
    for (size_t s = 0; s < swidth.size(); ++s) {
      StreamElem& se = hmm.state(j).streams[s];
      wt_[&se].sum.assign(se.num_mix(), 0.0f);
      for (MixtureElem& me : se.mix) {
        mu_[me.pdf->mean.get()].sum.assign(swidth[s], 0.0f);
        const int w = swidth[s];
        va_[cov_key(*me.pdf)].sum.assign(me.pdf->ckind == CovKind::Full ? w * (w + 1) / 2 : w, 0.0f);
      }
    }
  tran.assign(size_t(N) * N, 0.0f);
  occ.assign(N, 0.0f);
}

void ModelAccs::zero() {
  auto clear = [](auto& accs) {
    for (auto& kv : accs) {
      std::fill(kv.second.sum.begin(), kv.second.sum.end(), 0.0f);
      kv.second.occ = 0.0f;
    }
  };
  clear(wt_);
  clear(mu_);
  clear(va_);
  std::fill(tran.begin(), tran.end(), 0.0f);
  std::fill(occ.begin(), occ.end(), 0.0f);
}

void set_transitions(TransMat& tr, const ModelAccs& acc, int zero_code, const char* zero_fmt,
                     int sum_code) {
  const int N = tr.n;
  for (int i = 0; i + 1 < N; ++i) {
    float* row = &tr.logp[size_t(i) * N];
    row[0] = float(LZERO);
    const float occ = acc.occ[i];
    if (occ == 0.0f) raise(zero_code, strf(zero_fmt, i + 1));
    float sum = 0.0f;
    for (int k = 1; k < N; ++k) {
      row[k] = acc.tran[size_t(i) * N + k] / occ;
      sum += row[k];
    }
    if (sum_code && std::fabs(sum - 1.0) > 0.001)
      raise(sum_code, strf("UpTrans: row %d, sum=%f", i + 1, sum));
    for (int k = 1; k < N; ++k) {
      const float x = row[k] / sum;
      row[k] = x < MINLARG ? float(LZERO) : float(std::log(double(x)));
    }
  }
}

void rename_hmm(HmmSet& hs, HmmDef& hmm, const std::string& name) {
  const std::string old = hmm.name;
  for (char type : {'h', 'l'})
    if (MacroEntry* m = hs.find_macro(type, old)) hs.rename_macro(*m, name);
  hmm.name = name;
}

LoadedModel load_trainer_model(const TrainJob& job, int code, const char* where, Reporter& rep) {
  LoadedModel m;
  m.mcfg = MmfConfig::from_config(*job.config);
  m.hs = load_single_hmm(job.mmf_files, job.model_file, m.mcfg, &rep);
  if (m.hs.kind == HSetKind::Tied || m.hs.kind == HSetKind::Discrete)
    raise(code, strf("%s: only continuous-density models are supported", where));
  m.hmm = m.hs.find_physical(strip_extension(base_name(job.model_file)));
  if (!m.hmm) raise(code, strf("%s: cannot find hmm %s in hset", where, job.model_file.c_str()));
  require_diag_or_full(*m.hmm, code, where);
  return m;
}

void load_job_segments(const TrainJob& job, const HmmSet& hs, int code, int min_len,
                       SegmentStore& store) {
  const SegmentSource src{job.config, job.labels, job.label};
  const DataCheck check{hs.opts.parm_kind, hs.opts.vec_size, job.model_file, code, false};
  for (const std::string& f : job.data_files)
    visit_segments(
        f, src, check, [&](const SegmentSpan& sp) { return sp.length() >= min_len; },
        [&](const float* rows, int n) { store.add(rows, n); });
}

}  // namespace ghtk
