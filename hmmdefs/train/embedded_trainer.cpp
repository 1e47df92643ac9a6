#include "hmmdefs/train/embedded_trainer.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hmmdefs/model/likelihood.h"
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
      case 'a': case 's': case 'p':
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
  std::vector<ParamVec*> mean_vecs, var_vecs;
  std::vector<int> var_users;  // distinct Gaussians using each variance vector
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

}  // namespace

EmbeddedTrainer::EmbeddedTrainer(HmmSet& hs, const EmbeddedTrainerOptions& options, Reporter& rep)
    : hs_(hs), opts_(options), bind_(std::make_unique<Binding>()) {
  Binding& b = *bind_;
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(7399, "HERest: tied-mixture and discrete HMM sets are not supported");
  if (hs.opts.num_streams() > 1)
    raise(7399, "HERest: multiple data streams are not supported");
  flat_.dim = hs.opts.vec_size;
  std::unordered_map<const TransMat*, int> tmap;
  std::unordered_map<const StateInfo*, int> smap;
  std::unordered_map<const MixPdf*, int> gmap;
  std::unordered_map<const ParamVec*, int> umap, vmap;
  std::vector<float> variances;  // per Gaussian, for the likelihood blocks
  for (HmmDef* h : hs.physical_hmms()) {
    fb::FlatModel fm;
    fm.name = h->name;
    fm.n_states = h->num_states;
    b.model_index.emplace(h, static_cast<int>(b.models.size()));
    b.models.push_back(h);
    const int t = intern(tmap, b.trans, h->trans.get());
    fm.trans = t;
    if (t == static_cast<int>(flat_.trans.size())) {
      const TransMat& tm = *h->trans;
      fb::FlatTrans ft;
      ft.n = tm.n;
      ft.log_a.assign(tm.logp.begin(), tm.logp.end());
      ft.index_arcs();
      ft.min_dur = fb::min_duration(ft);
      if (ft.min_dur < 0) {
        rep.warning(7333, "SetMinDurs: Transition matrix with discontinuity");
        ft.min_dur = ft.a(1, ft.n) > LSMALL ? 0 : 1;
      }
      flat_.trans.push_back(std::move(ft));
    }
    for (int i = 1; i + 1 < h->num_states; ++i) {
      StateInfo* si = h->states[i].get();
      const int s = intern(smap, b.states, si);
      fm.states.push_back(s);
      if (s < static_cast<int>(flat_.states.size())) continue;
      fb::FlatState fs;
      fs.first_comp = static_cast<int>(flat_.comps.size());
      const StreamElem& se = si->streams.at(0);
      fs.n_comp = se.num_mix();
      flat_.max_mix = std::max(flat_.max_mix, fs.n_comp);
      for (const MixtureElem& me : se.mix) {
        MixPdf* mp = me.pdf.get();
        if (mp->ckind != CovKind::Diag)
          raise(7399, strf("HERest: model %s: only diagonal covariances are supported",
                           h->name.c_str()));
        const int g = intern(gmap, b.gauss, mp);
        if (g == static_cast<int>(flat_.gconst.size())) {
          flat_.gauss_mean.push_back(intern(umap, b.mean_vecs, mp->mean.get()));
          const int v = intern(vmap, b.var_vecs, mp->var.get());
          flat_.gauss_var.push_back(v);
          if (v >= static_cast<int>(b.var_users.size())) b.var_users.push_back(0);
          ++b.var_users[v];
          for (float m : mp->mean->v) flat_.mean.push_back(m);
          variances.insert(variances.end(), mp->var->v.begin(), mp->var->v.end());
          flat_.gconst.push_back(mp->gconst);
        }
        fb::MixComp c;
        c.gauss = g;
        c.weight = me.weight;
        // HTK keeps log weights in single precision (MixLogWeight).
        c.log_weight = me.weight <= MINMIX ? LZERO : static_cast<float>(std::log(me.weight));
        flat_.comps.push_back(c);
      }
      flat_.states.push_back(fs);
    }
    flat_.models.push_back(std::move(fm));
  }
  flat_.build_blocks(variances);
  flat_.n_mean_vecs = static_cast<int>(b.mean_vecs.size());
  flat_.n_var_vecs = static_cast<int>(b.var_vecs.size());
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
                                 const Observations& obs, const std::string& name,
                                 Reporter& rep) const {
  const ParmKind kind_mask = static_cast<ParmKind>(~(HASCOMPX | HASCRCC));
  if (obs.dim() != hs_.opts.vec_size)
    raise(7350, strf("CheckData: Vector size in %s[%d] is incompatible with hset [%d]",
                     name.c_str(), obs.dim(), hs_.opts.vec_size));
  if ((obs.kind & kind_mask) != (hs_.opts.parm_kind & kind_mask))
    raise(7350, strf("CheckData: Parameterisation in %s is incompatible with hset", name.c_str()));
  if (!ws.fb.run(models, obs.data.data(), obs.frames(), ws.utt, rep, name)) return false;
  ws.totals.add(ws.utt);
  return true;
}

void EmbeddedTrainer::add_totals(const Workspace& ws) { totals_.add(ws.totals); }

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
      out += strf(" %10f", static_cast<float>(totals_.value(layout_.state_off[s])));
    out += "\n";
  }
  return out;
}

// What one update pass keeps across models: the tied structures already
// updated (each is updated once, by its first user in scan order), the
// variance floor and the floored-variance counts HTK reports.
struct EmbeddedTrainer::UpdatePass {
  std::vector<char> trans_done, state_done, mean_done, var_done;
  std::vector<double> vfloor;
  int n_floor = 0, n_floor_mix = 0;
};

void EmbeddedTrainer::update(Reporter& rep) {
  const fb::UpdateFlags& uf = opts_.update;
  UpdatePass pass;
  pass.trans_done.assign(flat_.trans.size(), 0);
  pass.state_done.assign(flat_.states.size(), 0);
  pass.mean_done.assign(flat_.n_mean_vecs, 0);
  pass.var_done.assign(flat_.n_var_vecs, 0);
  // Variance floor: the varFloor1 macro if there is one, else -v.
  pass.vfloor.assign(flat_.dim, opts_.min_var);
  if (const ParamVec* vf = hs_.var_floor(1)) {
    if (vf->size() != flat_.dim)
      raise(7023, strf("SetVFloor: Macro varFloor1 has vector size %d, should be %d", vf->size(),
                       flat_.dim));
    for (int k = 0; k < flat_.dim; ++k) pass.vfloor[k] = vf->v[k];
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
        for (auto& me : h.states[i]->streams[0].mix) fix_gconst(*me.pdf);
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

// HTK's UpdateWeights: c_m = component occupation / state occupation, then
// FloorMixes.
void EmbeddedTrainer::update_weights(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  const int px = static_cast<int>(mi + 1);
  for (size_t si = 0; si < fm.states.size(); ++si) {
    const int s = fm.states[si];
    if (pass.state_done[s]) continue;
    pass.state_done[s] = 1;
    const size_t off = layout_.state_off[s];
    const double occi = totals_.value(off);
    StreamElem& se = bind_->states[s]->streams[0];
    if (!(occi > 0)) {
      rep.warning(2330, strf("UpdateWeights: Model %d[%s]: no use of mixtures in %d.%d", px,
                             fm.name.c_str(), static_cast<int>(si + 2), 1));
      continue;
    }
    for (int m = 0; m < se.num_mix(); ++m) {
      double x = totals_.value(off + 1 + m) / occi;
      if (x > 1.0) {
        if (x > 1.001)
          raise(2393, strf("UpdateWeights: Model %d[%s]: mix too big in %d.%d.%d %5.5f", px,
                           fm.name.c_str(), static_cast<int>(si + 2), 1, m + 1, x));
        x = 1.0;
      }
      se.mix[m].weight = static_cast<float>(x > MINMIX ? x : 0.0);
    }
    if (opts_.mix_weight_floor > 0.0) floor_mixes(se);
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

// Calls f(state position, component number, gaussian index) for each used
// component (weight > MINMIX) of model mi's states, in HTK's order.
template <class F>
void EmbeddedTrainer::for_used_components(size_t mi, F f) const {
  const fb::FlatModel& fm = flat_.models[mi];
  for (size_t si = 0; si < fm.states.size(); ++si) {
    const fb::FlatState& st = flat_.states[fm.states[si]];
    const StreamElem& se = bind_->states[fm.states[si]]->streams[0];
    for (int m = 0; m < st.n_comp; ++m)
      if (se.mix[m].weight > MINMIX) f(static_cast<int>(si), m, flat_.comps[st.first_comp + m].gauss);
  }
}

// HTK's UpdateVars: the second-order sums around the old mean, corrected
// by the mean's own shift unless the variance is tied (or the mean is not
// updated), then floored.
void EmbeddedTrainer::update_vars(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  const int dim = flat_.dim;
  for_used_components(mi, [&](int si, int m, int g) {
    const int u = flat_.gauss_mean[g], v = flat_.gauss_var[g];
    if (pass.var_done[v]) return;
    pass.var_done[v] = 1;
    const size_t uo = layout_.mean_off[u], vo = layout_.var_off[v];
    const double occ = totals_.value(vo);
    if (!(occ > 0.0)) {
      rep.warning(2330, strf("UpdateVars: Model %d[%s]: no use of variance %d.%d.%d",
                             static_cast<int>(mi + 1), fm.name.c_str(), si + 2, 1, m + 1));
      return;
    }
    const double mocc = totals_.value(uo);
    const bool shared =
        bind_->var_users[v] > 1 || !opts_.update.means || pass.mean_done[u] || mocc <= 0.0;
    bool floored = false;
    ParamVec& var = *bind_->var_vecs[v];
    for (int k = 0; k < dim; ++k) {
      const double md = shared ? 0.0 : totals_.value(uo + 1 + k) / mocc;
      double x = totals_.value(vo + 1 + k) / occ - md * md;
      if (x < pass.vfloor[k]) x = pass.vfloor[k], ++pass.n_floor, floored = true;
      var.v[k] = static_cast<float>(x);
    }
    if (floored) ++pass.n_floor_mix;
  });
}

// HTK's UpdateMeans: the old mean plus the occupation-weighted mean of the
// frames' offsets from it.
void EmbeddedTrainer::update_means(size_t mi, UpdatePass& pass, Reporter& rep) {
  const fb::FlatModel& fm = flat_.models[mi];
  const int dim = flat_.dim;
  for_used_components(mi, [&](int si, int m, int g) {
    const int u = flat_.gauss_mean[g];
    if (pass.mean_done[u]) return;
    pass.mean_done[u] = 1;
    const size_t uo = layout_.mean_off[u];
    const double occ = totals_.value(uo);
    if (!(occ > 0.0)) {
      rep.warning(2330, strf("UpdateMeans: Model %d[%s]: no use of mean %d.%d.%d",
                             static_cast<int>(mi + 1), fm.name.c_str(), si + 2, 1, m + 1));
      return;
    }
    ParamVec& mean = *bind_->mean_vecs[u];
    for (int k = 0; k < dim; ++k)
      mean.v[k] = static_cast<float>(mean.v[k] + totals_.value(uo + 1 + k) / occ);
  });
}

}  // namespace ghtk
