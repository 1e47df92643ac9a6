#include "hmmdefs/train/embedded_trainer.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

EmbeddedTrainerOptions EmbeddedTrainerOptions::from_config(const Config& cfg) {
  EmbeddedTrainerOptions opt;
  for (const char* mod : {"HFWDBKWD", "HFB"}) {  // HFB's configuration, as HTK reads it
    if (auto v = cfg.get_float(mod, "PRUNEINIT")) opt.prune.init = *v;
    if (auto v = cfg.get_float(mod, "PRUNEINC")) opt.prune.inc = *v;
    if (auto v = cfg.get_float(mod, "PRUNELIM")) opt.prune.limit = *v;
    if (auto v = cfg.get_float(mod, "MINFORPROB")) opt.prune.min_frwd = *v;
  }
  if (auto f = cfg.get_string("HEREST", "ACCFORMAT")) {
    const std::string v = to_upper(*f);
    if (v != "HTK" && v != "EXACT") raise(2319, "HERest: ACCFORMAT must be HTK or EXACT, not " + *f);
    opt.htk_acc_files = v == "HTK";
  }
  opt.acc_format.binary = cfg.bool_or("HTRAIN", "BINARYACCFORMAT", true);
  opt.acc_format.totals_binary = cfg.bool_or("HEREST", "BINARYACCFORMAT", true);
  opt.acc_format.natural_write = cfg.bool_or("HTRAIN", "NATURALWRITEORDER", false);
  opt.acc_format.natural_read = cfg.bool_or("HTRAIN", "NATURALREADORDER", false);
  return opt;
}

fb::UpdateFlags parse_update_flags(const std::string& letters) {
  fb::UpdateFlags f{false, false, false, false};
  for (char c : letters) {
    switch (c) {
      case 't': f.trans = true; break;
      case 'm': f.means = true; break;
      case 'v': f.vars = true; break;
      case 'w': f.weights = true; break;
      case 'a': f.xform = true; break;
      case 's': case 'p':
        raise(2320, strf("SetuFlags: update flag %c (adaptation) is not supported", c));
      default: raise(2320, strf("SetuFlags: Unknown update flag %c", c));
    }
  }
  return f;
}

// Which HmmSet object each flat index stands for.
struct EmbeddedTrainer::Binding {
  std::vector<HmmDef*> models;
  std::vector<TransMat*> trans;
  std::vector<StateInfo*> states;
  std::vector<MixPdf*> gauss;
  std::vector<ParamVec*> mean_vecs;
  std::vector<ParamVec*> var_vecs;  // diagonal covariances (null for full ones)
  std::vector<TriMat*> var_mats;    // full covariances (null for diagonal ones)
  std::vector<int> var_users;       // distinct Gaussians using each covariance
  std::unordered_map<const HmmDef*, int> model_index;
};

namespace {

template <class T>
int intern(std::unordered_map<const T*, int>& map, std::vector<T*>& list, T* p) {
  auto it = map.find(p);
  if (it != map.end()) return it->second;
  const int i = static_cast<int>(list.size());
  map.emplace(p, i);
  list.push_back(p);
  return i;
}

fb::FlatTrans flat_trans(const TransMat& tm, Reporter& rep) {
  fb::FlatTrans ft;
  ft.n = tm.n;
  ft.log_a.assign(tm.logp.begin(), tm.logp.end());
  ft.index_arcs();
  ft.min_dur = fb::min_duration(ft);
  if (ft.min_dur < 0) {
    rep.warning(7333, "SetMinDurs: Transition matrix with discontinuity");
    ft.min_dur = ft.a(1, ft.n) > LSMALL ? 0 : 1;
  }
  return ft;
}

}  // namespace

// Gathers the distinct structures of the set into the flat view, in HTK's
// scan order (models in table order, states, streams, components).
struct EmbeddedTrainer::Builder {
  HmmSet& hs;
  fb::FlatSet& flat;
  Binding& b;
  std::unordered_map<const TransMat*, int> tmap;
  std::unordered_map<const StateInfo*, int> smap;
  std::unordered_map<const MixPdf*, int> gmap;
  std::unordered_map<const ParamVec*, int> umap;
  std::unordered_map<const void*, int> vmap;
  std::vector<std::pair<int, const MixPdf*>> gaussians;

  int cov_index(MixPdf& mp, int s) {
    const bool full = mp.ckind == CovKind::Full;
    const void* key = full ? static_cast<const void*>(mp.inv.get()) : mp.var.get();
    auto it = vmap.find(key);
    if (it != vmap.end()) return it->second;
    const int v = static_cast<int>(flat.var_vecs.size());
    vmap.emplace(key, v);
    flat.var_vecs.push_back({s, flat.swidth[s], full});
    b.var_vecs.push_back(full ? nullptr : mp.var.get());
    b.var_mats.push_back(full ? mp.inv.get() : nullptr);
    b.var_users.push_back(0);
    return v;
  }

  int gaussian(MixPdf* mp, int s, const std::string& model) {
    if (mp->ckind != CovKind::Diag && mp->ckind != CovKind::Full)
      raise(7399, strf("HERest: model %s: only diagonal and full covariances are supported",
                       model.c_str()));
    const int g = intern(gmap, b.gauss, mp);
    if (g < flat.n_gauss()) return g;
    const int u = intern(umap, b.mean_vecs, mp->mean.get());
    if (u == static_cast<int>(flat.mean_vecs.size()))
      flat.mean_vecs.push_back({s, flat.swidth[s], false});
    const int v = cov_index(*mp, s);
    ++b.var_users[v];
    flat.gauss_stream.push_back(s);
    flat.gauss_mean.push_back(u);
    flat.gauss_var.push_back(v);
    flat.gauss_mean_off.push_back(flat.mean.size());
    for (float m : mp->mean->v) flat.mean.push_back(m);
    flat.gconst.push_back(mp->gconst);
    gaussians.emplace_back(s, mp);
    return g;
  }

  void state(StateInfo* si, const std::string& model) {
    fb::FlatState fs;
    fs.first_stream = static_cast<int>(flat.streams.size());
    for (int s = 0; s < flat.n_streams(); ++s) {
      const StreamElem& se = si->streams.at(s);
      fb::FlatStream st;
      st.first_comp = static_cast<int>(flat.comps.size());
      st.n_comp = se.num_mix();
      flat.max_mix = std::max(flat.max_mix, st.n_comp);
      for (const MixtureElem& me : se.mix) {
        fb::MixComp c;
        c.gauss = gaussian(me.pdf.get(), s, model);
        c.weight = me.weight;
        // HTK keeps log weights in single precision (MixLogWeight).
        c.log_weight = me.weight <= MINMIX ? LZERO : static_cast<float>(std::log(me.weight));
        flat.comps.push_back(c);
      }
      flat.streams.push_back(st);
    }
    flat.states.push_back(fs);
  }

  void model(HmmDef* h, Reporter& rep) {
    fb::FlatModel fm;
    fm.name = h->name;
    fm.n_states = h->num_states;
    b.model_index.emplace(h, static_cast<int>(b.models.size()));
    b.models.push_back(h);
    fm.trans = intern(tmap, b.trans, h->trans.get());
    if (fm.trans == static_cast<int>(flat.trans.size())) flat.trans.push_back(flat_trans(*h->trans, rep));
    for (int i = 1; i + 1 < h->num_states; ++i) {
      StateInfo* si = h->states[i].get();
      const int s = intern(smap, b.states, si);
      fm.states.push_back(s);
      if (s == static_cast<int>(flat.states.size())) state(si, h->name);
    }
    flat.models.push_back(std::move(fm));
  }
};

EmbeddedTrainer::EmbeddedTrainer(HmmSet& hs, const EmbeddedTrainerOptions& options, Reporter& rep)
    : hs_(hs), opts_(options), bind_(std::make_unique<Binding>()) {
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(7399, "HERest: tied-mixture and discrete HMM sets are not supported");
  flat_.dim = hs.opts.vec_size;
  if (hs.input_xform) flat_.input_log_det = hs.input_xform->xform.log_det;
  flat_.swidth = hs.opts.swidth;
  flat_.soffset.assign(flat_.swidth.size(), 0);
  for (size_t s = 1; s < flat_.swidth.size(); ++s)
    flat_.soffset[s] = flat_.soffset[s - 1] + flat_.swidth[s - 1];
  Builder build{hs, flat_, *bind_, {}, {}, {}, {}, {}, {}};
  for (HmmDef* h : hs.physical_hmms()) build.model(h, rep);
  flat_.gaussians = StreamGaussians(flat_.swidth, build.gaussians, 1);
  layout_ = AccLayout::build(flat_);
  totals_ = AccTotals(layout_, flat_.models.size());
  fingerprint_ = set_fingerprint(flat_, layout_);
}

EmbeddedTrainer::~EmbeddedTrainer() = default;

EmbeddedTrainer::Workspace::Workspace(const fb::FlatSet& set, const AccLayout& layout,
                                     const EmbeddedTrainerOptions& o, size_t n_models)
    : fb(set, o.prune, o.update), utt(layout), totals(layout, n_models) {}

std::unique_ptr<EmbeddedTrainer::Workspace> EmbeddedTrainer::make_workspace() const {
  return std::make_unique<Workspace>(flat_, layout_, opts_, flat_.models.size());
}

std::vector<int> EmbeddedTrainer::model_sequence(const Transcription& tr) const {
  std::vector<int> seq;
  if (tr.alternatives.empty()) return seq;
  for (const Label& l : tr.alternatives.front().labels) {
    const HmmDef* h = hs_.find_logical(l.name);
    if (!h) raise(7321, strf("CreateInsts: Unknown label %s", l.name.c_str()));
    seq.push_back(bind_->model_index.at(h));
  }
  return seq;
}

bool EmbeddedTrainer::accumulate(Workspace& ws, const std::vector<int>& models,
                                 const Observations& obs, const std::string& name, Reporter& rep,
                                 const Observations* update_obs) const {
  const ParmKind kind_mask = static_cast<ParmKind>(~(HASCOMPX | HASCRCC));
  if (obs.dim() != hs_.opts.vec_size)
    raise(7350, strf("CheckData: Vector size in %s[%d] is incompatible with hset [%d]",
                     name.c_str(), obs.dim(), hs_.opts.vec_size));
  if ((obs.kind & kind_mask) != (hs_.opts.parm_kind & kind_mask))
    raise(7350, strf("CheckData: Parameterisation in %s is incompatible with hset", name.c_str()));
  const float* update = nullptr;
  if (update_obs) {
    if (update_obs->dim() != obs.dim() || update_obs->frames() != obs.frames())
      raise(7350, strf("CheckData: the data for the update of %s differ in size", name.c_str()));
    update = update_obs->data.data();
  }
  if (!ws.fb.run(models, obs.data.data(), update, obs.frames(), ws.utt, rep, name)) return false;
  ws.totals.add(ws.utt);
  return true;
}

void EmbeddedTrainer::add_totals(const Workspace& ws) { totals_.add(ws.totals); }

MixPdf* EmbeddedTrainer::gaussian(int g) const { return bind_->gauss[g]; }

HtkAccFormat EmbeddedTrainer::htk_format() const {
  HtkAccFormat f = opts_.acc_format;
  f.means = opts_.update.means;
  f.vars = opts_.update.vars;
  return f;
}

std::string EmbeddedTrainer::format_accs() const {
  return opts_.htk_acc_files ? format_htk_accs(flat_, layout_, totals_, htk_format())
                             : totals_.format(fingerprint_);
}

void EmbeddedTrainer::add_accs(const std::string& data, const std::string& path) {
  if (looks_like_htk_accs(data))
    totals_.add(parse_htk_accs(data, path, flat_, layout_, htk_format()));
  else
    totals_.add(AccTotals::parse(data, path, fingerprint_, layout_.size, flat_.models.size()));
}

std::string EmbeddedTrainer::format_stats() const {
  std::string out;
  for (size_t m = 0; m < flat_.models.size(); ++m) {
    const fb::FlatModel& fm = flat_.models[m];
    out += strf("%4d %14s %4d ", static_cast<int>(m + 1), rewrite_string(fm.name, '"').c_str(),
                static_cast<int>(totals_.examples(m)));
    for (int s : fm.states)
      out += strf(" %10f", static_cast<float>(
                               totals_.value(layout_.stream_off[flat_.states[s].first_stream])));
    out += "\n";
  }
  return out;
}

// What one update pass keeps across models: the tied structures already
// updated (each is updated once, by its first user in scan order), the
// variance floors and the floored-variance counts HTK reports.
struct EmbeddedTrainer::UpdatePass {
  std::vector<char> trans_done, state_done, mean_done, var_done;
  std::vector<std::vector<float>> vfloor;  // per stream
  int n_floor = 0, n_floor_mix = 0;
};

void EmbeddedTrainer::update(Reporter& rep) {
  const fb::UpdateFlags& uf = opts_.update;
  UpdatePass pass;
  pass.trans_done.assign(flat_.trans.size(), 0);
  pass.state_done.assign(flat_.states.size(), 0);
  pass.mean_done.assign(flat_.mean_vecs.size(), 0);
  pass.var_done.assign(flat_.var_vecs.size(), 0);
  // Variance floors (HTK's SetVFloor): macro varFloor<s> if there is one,
  // else -v.
  for (int s = 0; s < flat_.n_streams(); ++s) {
    const int w = flat_.swidth[s];
    pass.vfloor.emplace_back(w, static_cast<float>(opts_.min_var));
    if (const ParamVec* vf = hs_.var_floor(s + 1)) {
      if (vf->size() != w)
        raise(7023, strf("SetVFloor: Macro varFloor%d has vector size %d, should be %d", s + 1,
                         vf->size(), w));
      pass.vfloor[s] = vf->v;
    }
  }
  for (size_t mi = 0; mi < flat_.models.size(); ++mi) {
    const fb::FlatModel& fm = flat_.models[mi];
    const int64_t n = totals_.examples(mi);
    if (n < opts_.min_examples)
      rep.warning(2331, strf("UpdateModels: %s[%d] copied: only %d egs\n", fm.name.c_str(),
                             static_cast<int>(mi + 1), static_cast<int>(n)));
    if (!(n >= opts_.min_examples && n > 0)) continue;
    if (uf.trans) update_trans(mi, pass, rep);
    if (flat_.max_mix > 1 && uf.weights) update_weights(mi, pass, rep);
    // Variances before means: the variance update uses the mean
    // statistics before the mean moves (HTK's order).
    if (uf.vars) update_vars(mi, pass, rep);
    if (uf.means) update_means(mi, pass, rep);
    if (uf.means || uf.vars) {
      HmmDef& h = *bind_->models[mi];
      for (int i = 1; i + 1 < h.num_states; ++i)
        for (StreamElem& se : h.states[i]->streams)
          for (MixtureElem& me : se.mix)
            if (me.weight > MINMIX) fix_mix_gconst(*me.pdf);
    }
  }
  if (rep.tracing(1) && pass.n_floor > 0)
    rep.printf("Total %d floored variance elements in %d different mixes\n", pass.n_floor,
               pass.n_floor_mix);
}

// HTK's UpdateTrans: a_ij = transition count / occupation of state i.
void EmbeddedTrainer::update_trans(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  if (pass.trans_done[fm.trans]) return;
  pass.trans_done[fm.trans] = 1;
  const int N = flat_.trans[fm.trans].n;
  const size_t off = layout_.trans_off[fm.trans];
  TransMat& tm = *bind_->trans[fm.trans];
  for (int i = 1; i < N; ++i) {
    const double occi = totals_.value(off + i - 1);
    if (occi > 0.0) {
      for (int j = 2; j <= N; ++j) {
        const double x = totals_.value(off + N + (i - 1) * N + (j - 1)) / occi;
        tm.set_prob(i - 1, j - 1, x);
      }
    } else {
      rep.warning(2326, strf("UpdateTrans: Model %d[%s]: no transitions out of state %d",
                             static_cast<int>(mi + 1), fm.name.c_str(), i));
    }
  }
}

// HTK's UpdateWeights, stream by stream: c_m = component occupation /
// stream occupation, then FloorMixes.
void EmbeddedTrainer::update_weights(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  const int px = static_cast<int>(mi + 1);
  for (size_t si = 0; si < fm.states.size(); ++si) {
    const int s = fm.states[si];
    if (pass.state_done[s]) continue;
    pass.state_done[s] = 1;
    for (int k = 0; k < flat_.n_streams(); ++k) {
      const size_t off = layout_.stream_off[flat_.states[s].first_stream + k];
      const double occi = totals_.value(off);
      StreamElem& se = bind_->states[s]->streams[k];
      if (!(occi > 0)) {
        rep.warning(2330, strf("UpdateWeights: Model %d[%s]: no use of mixtures in %d.%d", px,
                               fm.name.c_str(), static_cast<int>(si + 2), k + 1));
        continue;
      }
      for (int m = 0; m < se.num_mix(); ++m) {
        double x = totals_.value(off + 1 + m) / occi;
        if (x > 1.0) {
          if (x > 1.001)
            raise(2393, strf("UpdateWeights: Model %d[%s]: mix too big in %d.%d.%d %5.5f", px,
                             fm.name.c_str(), static_cast<int>(si + 2), k + 1, m + 1, x));
          x = 1.0;
        }
        se.mix[m].weight = static_cast<float>(x > MINMIX ? x : 0.0);
      }
      if (opts_.mix_weight_floor > 0.0) floor_mixes(se);
    }
  }
}

// HTK's FloorMixes, in single precision as HTK: weights below the floor are
// raised to it and the others scaled so that they still sum to 1.
void EmbeddedTrainer::floor_mixes(StreamElem& se) const {
  const float floor = static_cast<float>(opts_.mix_weight_floor);
  float sum = 0, fsum = 0;
  for (auto& me : se.mix) {
    if (me.weight > floor) sum += me.weight;
    else fsum += floor, me.weight = floor;
  }
  if (fsum > 1.0f) raise(2327, "FloorMixes: Floor sum too large");
  if (fsum == 0.0f) return;
  if (sum == 0.0f) raise(2328, "FloorMixes: No mixture weights above floor");
  const float scale = (1.0f - fsum) / sum;
  for (auto& me : se.mix)
    if (me.weight > floor) me.weight *= scale;
}

// Calls f(state position, stream, component number, gaussian index) for
// each used component (weight > MINMIX) of model mi's states, in HTK's
// order.
template <class F>
void EmbeddedTrainer::for_used_components(size_t mi, F f) const {
  const fb::FlatModel& fm = flat_.models[mi];
  for (size_t si = 0; si < fm.states.size(); ++si)
    for (int k = 0; k < flat_.n_streams(); ++k) {
      const fb::FlatStream& st = flat_.stream(fm.states[si], k);
      const StreamElem& se = bind_->states[fm.states[si]]->streams[k];
      for (int m = 0; m < st.n_comp; ++m)
        if (se.mix[m].weight > MINMIX)
          f(static_cast<int>(si), k, m, flat_.comps[st.first_comp + m].gauss);
    }
}

// HTK's UpdateVars: the second-order sums around the old mean, corrected
// by the mean's own shift unless the variance is tied (or the mean is not
// updated), then floored; a full covariance is inverted again.
void EmbeddedTrainer::update_vars(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  for_used_components(mi, [&](int si, int k, int m, int g) {
    const int u = flat_.gauss_mean[g], v = flat_.gauss_var[g];
    if (pass.var_done[v]) return;
    pass.var_done[v] = 1;
    const size_t uo = layout_.mean_off[u], vo = layout_.var_off[v];
    const double occ = totals_.value(vo);
    if (!(occ > 0.0)) {
      rep.warning(2330, strf("UpdateVars: Model %d[%s]: no use of variance %d.%d.%d",
                             static_cast<int>(mi + 1), fm.name.c_str(), si + 2, k + 1, m + 1));
      return;
    }
    const double mocc = totals_.value(uo);
    const bool shared =
        bind_->var_users[v] > 1 || !opts_.update.means || pass.mean_done[u] || mocc <= 0.0;
    auto mean_shift = [&](int d) { return shared ? 0.0 : totals_.value(uo + 1 + d) / mocc; };
    const std::vector<float>& floor = pass.vfloor[k];
    const int w = flat_.var_vecs[v].width;
    bool floored = false;
    auto floor_at = [&](int d, float x) {
      if (x < floor[d]) x = floor[d], ++pass.n_floor, floored = true;
      return x;
    };
    if (TriMat* cov = bind_->var_mats[v]) {
      for (int d = 0; d < w; ++d)
        for (int e = 0; e <= d; ++e) {
          float x = static_cast<float>(totals_.value(vo + 1 + d * (d + 1) / 2 + e) / occ -
                                       mean_shift(d) * mean_shift(e));
          if (d == e) x = floor_at(d, x);
          cov->at(d, e) = x;
        }
      cov_invert(*cov);
    } else {
      ParamVec& var = *bind_->var_vecs[v];
      for (int d = 0; d < w; ++d) {
        const double md = mean_shift(d);
        var.v[d] = floor_at(d, static_cast<float>(totals_.value(vo + 1 + d) / occ - md * md));
      }
    }
    if (floored) ++pass.n_floor_mix;
  });
}

// HTK's UpdateMeans: the old mean plus the occupation-weighted mean of the
// frames' offsets from it.
void EmbeddedTrainer::update_means(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  for_used_components(mi, [&](int si, int k, int m, int g) {
    const int u = flat_.gauss_mean[g];
    if (pass.mean_done[u]) return;
    pass.mean_done[u] = 1;
    const size_t uo = layout_.mean_off[u];
    const double occ = totals_.value(uo);
    if (!(occ > 0.0)) {
      rep.warning(2330, strf("UpdateMeans: Model %d[%s]: no use of mean %d.%d.%d",
                             static_cast<int>(mi + 1), fm.name.c_str(), si + 2, k + 1, m + 1));
      return;
    }
    ParamVec& mean = *bind_->mean_vecs[u];
    for (int d = 0; d < mean.size(); ++d)
      mean.v[d] = static_cast<float>(mean.v[d] + totals_.value(uo + 1 + d) / occ);
  });
}

}  // namespace ghtk
