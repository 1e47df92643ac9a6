#include "tools/herest_adapt.h"

#include <algorithm>
#include <memory>

#include "hmmdefs/adapt/adapt_library.h"
#include "hmmdefs/adapt/adapt_settings.h"
#include "hmmdefs/adapt/adapt_writer.h"
#include "hmmdefs/adapt/apply_xform.h"
#include "hmmdefs/adapt/speaker_stats.h"
#include "hmmdefs/adapt/xform_estimate.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm_obs.h"

namespace ghtk {

std::optional<std::string> find_xform_file(const std::vector<std::string>& dirs,
                                           const std::string& name, const std::string& path) {
  if (!path.empty() && file_exists(path)) return path;
  for (const std::string& d : dirs) {
    const std::string f = join_path(d, name);
    if (file_exists(f)) return f;
  }
  return std::nullopt;
}

namespace {

// HTK's NameOf: a configured name may be a path; its macro is the base name.
std::string macro_name_of(const std::string& s) { return base_name(s); }

// The flat Gaussians' components in a speaker's statistics.
class StatsSink : public fb::ComponentSink {
 public:
  StatsSink(SpeakerStats& st, const EmbeddedTrainer& tr) : st_(st) {
    const int n = static_cast<int>(tr.flat().gauss_stream.size());
    comp_.resize(n);
    for (int g = 0; g < n; ++g) comp_[g] = st.component_of(tr.gaussian(g));
  }
  void add(int gauss, int t, double lr, const float* obs) override {
    if (comp_[gauss] >= 0) st_.add(comp_[gauss], t, lr, obs);
  }

 private:
  SpeakerStats& st_;
  std::vector<int> comp_;
};

// "SPEAKER.EXT" (HTK's MakeFN of the speaker with the extension).
std::string speaker_file(const std::string& spkr, const std::optional<std::string>& ext) {
  return ext ? spkr + "." + *ext : spkr;
}

class AdaptRun {
 public:
  AdaptRun(const AdaptJob& job, HmmSet& hs, EmbeddedTrainer& trainer,
           const EmbeddedTrainerOptions& train, const Config& cfg, bool binary, Reporter& r)
      : job_(job),
        hs_(hs),
        trainer_(&trainer),
        train_(train),
        cfg_(cfg),
        binary_(binary),
        r_(r),
        settings_(AdaptSettings::from_config(cfg)),
        library_(hs, [this](const std::string& name) { return find(name); }) {
    load_classes();
    stats_ =
        std::make_unique<SpeakerStats>(*bclass_, settings_.kind, class_blocks(*bclass_, settings_));
    new_workspace();
  }
  EmbeddedTrainer& trainer() { return *trainer_; }
  EmbeddedTrainer::Workspace& workspace() { return *ws_; }
  const LinXForm* feature_xform() const { return feature_xform_; }

  // HTK's UpdateSpkrStats: true when file (null: the end) starts a speaker.
  bool next_file(const std::string* file) {
    std::string spkr;
    if (file && !mask_match(job_.speaker_mask, *file, &spkr))
      raise(999, "Output xform mask " + job_.speaker_mask + " does not match filename " + *file);
    bool change = false, reset = false;
    if (!file || spkr != current_ || n_speakers_ == 0) {
      change = reset = n_speakers_ > 0;
      if (n_speakers_ > 0) finish_speaker();
      ++n_speakers_;
      current_ = spkr;
    }
    if (file && job_.use_input_xform) use_input_xform(*file, reset);
    if (!file && !settings_.keep_distinct) save_tmf();
    return change;
  }

 private:
  std::optional<MacroFile> find(const std::string& name) {
    const auto it = paths_.find(name);
    const std::string hint = it == paths_.end() ? "" : it->second;
    std::optional<std::string> f = find_xform_file(job_.xform_dirs, name, hint);
    if (!f) return std::nullopt;
    return MacroFile{*f, read_file(*f, 7010, "InitXFormScanner")};
  }

  // HTK's CreateAdaptXForm at start-up: the base classes (or the tree).
  void load_classes() {
    if (settings_.adapt_kind == AdaptKind::Tree) {
      if (!settings_.reg_tree) raise(999, "GetRegTree: No regression tree macro name specified\n");
      const std::string name = macro_name_of(*settings_.reg_tree);
      paths_[name] = *settings_.reg_tree;
      tree_ = library_.reg_tree(name);
      bclass_ = tree_->bclass;
    } else {
      std::string path = "global";
      if (settings_.base_class)
        path = *settings_.base_class;
      else
        r_.warning(-1, "No baseclass macro name specified - global transform assumed");
      const std::string name = macro_name_of(path);
      paths_[name] = path;
      bclass_ = library_.base_class(name);
    }
  }

  // HTK's input-transform part of UpdateSpkrStats: a new speaker's
  // transform (or the same again after a transform was made) is applied.
  void use_input_xform(const std::string& file, bool reset) {
    std::string spkr;
    if (!mask_match(job_.speaker_mask, file, &spkr))
      raise(999, "Input xform mask " + job_.speaker_mask + " does not match filename " + file);
    if (spkr == input_speaker_ && !reset) return;
    if (settings_.trace & kTraceSpeaker) r_.printf("Using input transform %s\n", spkr.c_str());
    input_speaker_ = spkr;
    const AdaptXFormPtr x = library_.xform(speaker_file(spkr, job_.in_ext));
    feature_xform_ = shared_feature_xform(*x);
    means_.apply(*x);
    own_ = std::make_unique<EmbeddedTrainer>(hs_, train_, r_);  // the adapted models
    trainer_ = own_.get();
    new_workspace();
    ws_->fb.set_log_det(feature_xform_ ? static_cast<float>(0.5 * feature_xform_->log_det) : 0.0f);
  }

  void new_workspace() {
    ws_ = trainer_->make_workspace();
    sink_ = std::make_unique<StatsSink>(*stats_, *trainer_);
    ws_->fb.set_sink(sink_.get());
  }

  void finish_speaker() {
    if (settings_.trace & kTraceSpeaker)
      r_.printf("Generating transform %s (%i)\n", current_.c_str(), n_speakers_);
    means_.restore();  // statistics of the original models (HTK's ResetComp)
    stats_->flush();
    XFormEstimateLog log;
    AdaptXForm x = estimate_xform(bclass_, tree_.get(), *stats_, settings_, log);
    for (const std::string& l : log.lines) r_.print(l + "\n");
    x.macro = speaker_file(current_, job_.out_ext);
    if (settings_.keep_distinct) {
      const std::string f = join_path(job_.out_dir, x.macro);
      write_file_atomic(f, format_adapt_xform(x, binary_), 7011,
                        ("SaveOneXForm: Cannot create output file " + f).c_str());
    } else {
      made_.push_back(std::move(x));
    }
    stats_->clear();
  }

  // HTK's SaveAllXForms: the transforms made, in its macro-table order.
  void save_tmf() {
    std::vector<size_t> order(made_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      const uint32_t ha = macro_hash(made_[a].macro), hb = macro_hash(made_[b].macro);
      return ha != hb ? ha < hb : a > b;  // newest first within a bucket
    });
    std::string out;
    // HMODEL: SAVEBASECLASS, SAVEREGTREE: the classes (and tree) first.
    const int streams = hs_.opts.num_streams();
    if (cfg_.bool_or("HMODEL", "SAVEBASECLASS", false))
      out += format_base_class(*bclass_, binary_, streams);
    if (tree_ && cfg_.bool_or("HMODEL", "SAVEREGTREE", false))
      out += format_reg_tree(*tree_, binary_, streams);
    for (size_t i : order) out += format_adapt_xform(made_[i], binary_);
    const std::string f = join_path(job_.out_dir, job_.tmf.value_or("TMF"));
    write_file_atomic(f, out, 7011, ("SaveAllXForm: Cannot create output file " + f).c_str());
  }

  const AdaptJob& job_;
  HmmSet& hs_;
  EmbeddedTrainer* trainer_;
  const EmbeddedTrainerOptions& train_;
  std::unique_ptr<EmbeddedTrainer> own_;  // with -a: the trainer of the adapted models
  std::unique_ptr<EmbeddedTrainer::Workspace> ws_;
  const Config& cfg_;
  bool binary_;
  Reporter& r_;
  AdaptSettings settings_;
  AdaptLibrary library_;
  std::map<std::string, std::string> paths_;
  BaseClassPtr bclass_;
  RegTreePtr tree_;
  std::unique_ptr<SpeakerStats> stats_;
  std::unique_ptr<StatsSink> sink_;
  MeanStore means_;
  const LinXForm* feature_xform_ = nullptr;
  std::string input_speaker_;
  std::string current_;
  int n_speakers_ = 0;
  std::vector<AdaptXForm> made_;
};

Observations read_model_obs(const std::string& file, const Config& cfg, const EmbeddedTrainer& tr) {
  Observations obs = read_observations(file, cfg, 7350, "HFB");
  to_stream_order(obs.data, obs.kind, tr.flat().swidth);
  return obs;
}

// One file's statistics; false when it cannot be aligned. With a CMLLR
// input transform the frames aligned are transformed, the ones accumulated
// are not.
bool accumulate_file(AdaptRun& run, const std::string& file, const LabelStore& labels,
                     const Config& cfg, Reporter& r) {
  EmbeddedTrainer& tr = run.trainer();
  const std::vector<int> models = tr.model_sequence(labels.load_for(file));
  if (models.empty()) {
    r.warning(7325, strf("LoadUtterance: No labels in file %s", labels.label_name_for(file).c_str()));
    return false;
  }
  const Observations obs = read_model_obs(file, cfg, tr);
  const LinXForm* xf = run.feature_xform();
  if (!xf) return tr.accumulate(run.workspace(), models, obs, file, r);
  Observations aligned = obs;
  for (int t = 0; t < aligned.frames(); ++t)
    apply_lin_xform(*xf, aligned.data.row(t).data(), aligned.dim());
  return tr.accumulate(run.workspace(), models, aligned, file, r, &obs);
}

}  // namespace

void run_adapt(const AdaptJob& job, HmmSet& hs, EmbeddedTrainer& trainer,
               const EmbeddedTrainerOptions& train, const std::vector<std::string>& files,
               const LabelStore& labels, const Config& cfg, bool binary, Reporter& r) {
  AdaptRun run(job, hs, trainer, train, cfg, binary, r);
  double log_prob = 0.0;  // HTK's totalPr and totalT
  long frames = 0;
  int spk_utts = 0;
  for (const std::string& file : files) {
    if (run.next_file(&file)) spk_utts = 0;
    if (job.max_speaker_utts == 0 || spk_utts < job.max_speaker_utts) {
      if (r.tracing(1))
        r.printf(" Processing Data: %s; Label %s\n", base_name(file).c_str(),
                 base_name(labels.label_name_for(file)).c_str());
      if (accumulate_file(run, file, labels, cfg, r)) {
        log_prob += run.workspace().utt.log_prob;
        frames += run.workspace().utt.frames;
      }
    }
    ++spk_utts;
  }
  run.next_file(nullptr);
  if (r.tracing(1))
    r.printf("Reestimation complete - average log prob per frame = %e (%d frames)\n",
             log_prob / static_cast<double>(frames), static_cast<int>(frames));
}

}  // namespace ghtk
