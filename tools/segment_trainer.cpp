#include "tools/segment_trainer.h"

#include <unordered_map>

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/progress.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {

namespace {

// The kind as the data holds it: storage qualifiers are not part of it.
ParmKind data_kind(ParmKind k) { return k & ~ParmKind(HASCOMPX | HASCRCC); }

void check_data(const std::string& fn, const Observations& obs, const DataCheck& c) {
  const ParmKind k = data_kind(obs.kind);
  const bool size_bad = obs.dim() != c.vec_size;
  const bool kind_bad = k != data_kind(c.kind);
  const std::string size_msg =
      strf("CheckData: Vector size in %s[%d] is incompatible with hmm %s[%d]", fn.c_str(),
           obs.dim(), c.model_file.c_str(), c.vec_size);
  if (c.hcompv_style) {
    if (size_bad) raise(c.code, size_msg);
    if (kind_bad)
      raise(c.code, strf("CheckData: Parameterisation in %s is incompatible with hmm %s",
                         fn.c_str(), c.model_file.c_str()));
  } else {
    if (kind_bad)
      raise(c.code, strf("CheckData: Parameterisation in %s[%s] is incompatible with hmm %s[%s]",
                         fn.c_str(), kind_to_string(k).c_str(), c.model_file.c_str(),
                         kind_to_string(data_kind(c.kind)).c_str()));
    if (size_bad) raise(c.code, size_msg);
  }
}

}  // namespace

int visit_segments(const std::string& data_file, const SegmentSource& src,
                   const DataCheck& check, const SegmentFilter& keep,
                   const std::function<void(const float*, int)>& visit) {
  Observations obs = read_observations(data_file, *src.config, check.code, "LoadFile", src.xform);
  check_data(data_file, obs, check);
  to_stream_order(obs.data, obs.kind, check.swidth);
  const int n = obs.frames();
  if (src.label.empty()) {
    SegmentSpan all{0, n - 1};
    if (n > 0 && keep(all)) visit(obs.data.data(), n);
    return n;
  }
  const Transcription trans = src.labels->load_for(data_file);
  if (trans.alternatives.empty()) return 0;
  const double period = double(obs.sample_period);
  int visited = 0;
  for (const Label& l : trans.alternatives.front().labels) {
    if (l.name != src.label) continue;
    SegmentSpan sp{int(long(double(l.start) / period)), int(long(double(l.end) / period))};
    if (sp.last >= n) sp.last = n - 1;
    if (sp.first < 0 || sp.first > sp.last || !keep(sp)) continue;
    visit(obs.data.data() + size_t(sp.first) * obs.dim(), sp.length());
    visited += sp.length();
  }
  return visited;
}

LoadedModel load_trainer_model(const TrainJob& job, int load_code, int code, const char* where,
                               Reporter& rep) {
  LoadedModel m;
  m.mcfg = MmfConfig::from_config(*job.config);
  m.hs = with_frame(load_code, strf("%s: LoadHMMSet failed", where),
                    [&] { return load_single_hmm(job.mmf_files, job.model_file, m.mcfg, &rep); });
  check_input_xform(m.hs);
  adopt_config_xform(m.hs, *job.config);
  if (m.hs.kind == HSetKind::Tied || m.hs.kind == HSetKind::Discrete)
    raise(code, strf("%s: only continuous-density models are supported", where));
  m.hmm = m.hs.find_physical(strip_extension(base_name(job.model_file)));
  if (!m.hmm) raise(code, strf("%s: cannot find hmm %s in hset", where, job.model_file.c_str()));
  require_diag_or_full(*m.hmm, code, where);
  return m;
}

void load_job_segments(const TrainJob& job, const HmmSet& hs, int code, int min_len,
                       SegmentStore& store, Reporter& rep) {
  ProgressLine progress(rep.tool(), static_cast<long>(job.data_files.size()), {&rep});
  const std::optional<FeatureXForm> xf = observation_xform(hs);
  const SegmentSource src{job.config, job.labels, job.label, xform_ptr(xf)};
  const DataCheck check{hs.opts.parm_kind, hs.opts.vec_size, job.model_file, code, false,
                        hs.opts.swidth};
  for (const std::string& f : job.data_files)
    progress.file_done(visit_segments(
        f, src, check, [&](const SegmentSpan& sp) { return sp.length() >= min_len; },
        [&](const float* rows, int n) { store.add(rows, n); }));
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

}  // namespace ghtk
