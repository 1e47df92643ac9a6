#include "tools/herest.h"

#include <exception>
#include <memory>
#include <optional>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/ordered_parallel.h"
#include "htkio/base/progress.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {

namespace {

// A data file as the models see it: read and put in stream order.
Observations model_observations(const std::string& file, const Config& cfg,
                                const EmbeddedTrainer& trainer, const FeatureXForm* xf) {
  Observations obs = read_observations(file, cfg, 7350, "HFB", xf);
  to_stream_order(obs.data, obs.kind, trainer.flat().swidth);
  return obs;
}

}  // namespace

int accumulate_files(EmbeddedTrainer& trainer, const std::vector<std::string>& files,
                     const LabelStore& labels, const Config& cfg, int threads, Reporter& rep,
                     bool two_data_files, const FeatureXForm* xf) {
  const size_t step = two_data_files ? 2 : 1, n = files.size() / step;
  const Config align_cfg = two_data_files ? cfg.channel("HPARM1", "HPARM") : cfg;
  const Config update_cfg = cfg.channel("HPARM2", "HPARM");
  std::vector<std::unique_ptr<EmbeddedTrainer::Workspace>> spaces;
  for (int w = 0; w < worker_count(n, threads); ++w)
    spaces.push_back(trainer.make_workspace());
  struct Item {
    const std::string* file = nullptr;
    Transcription labels;
    std::exception_ptr label_error;
    std::string log;
    bool skipped = false;
    long frames = 0;
  };
  int skipped = 0;
  ProgressLine progress(rep.tool(), static_cast<long>(n), {&rep});
  run_in_order<Item>(
      n, threads,
      // HTK's MLF search remembers where its last hit was, so transcriptions
      // are looked up in file order.
      [&](size_t i, Item& it) {
        it.file = &files[i * step];
        try {
          it.labels = labels.load_for(*it.file);
        } catch (...) {
          it.label_error = std::current_exception();
        }
      },
      [&](int w, Item& it) {
        const std::string& file = *it.file;
        Reporter r(rep.tool(), &it.log, rep.trace());
        if (r.tracing(1))
          r.printf(" Processing Data: %s; Label %s\n", base_name(file).c_str(),
                   base_name(labels.label_name_for(file)).c_str());
        if (it.label_error) std::rethrow_exception(it.label_error);
        const std::vector<int> models = trainer.model_sequence(it.labels);
        if (models.empty()) {
          r.warning(7325, strf("LoadUtterance: No labels in file %s",
                               labels.label_name_for(file).c_str()));
          it.skipped = true;
          return;
        }
        const Observations obs = model_observations(file, align_cfg, trainer, xf);
        it.frames = obs.frames();
        if (!two_data_files) {
          it.skipped = !trainer.accumulate(*spaces[w], models, obs, file, r);
          return;
        }
        const std::string& second = *(it.file + 1);
        const Observations update = model_observations(second, update_cfg, trainer, xf);
        if (update.frames() != obs.frames())
          raise(7326, "HFB: Paired training files must be same length for single pass retraining");
        it.skipped = !trainer.accumulate(*spaces[w], models, obs, file, r, &update);
      },
      [&](Item& it) {
        rep.print(it.log);
        rep.flush();
        if (it.skipped) ++skipped;
        progress.file_done(it.frames);
      },
      [&](Item& it) {
        rep.print(it.log);
        rep.flush();
      });
  for (const auto& ws : spaces) trainer.add_totals(*ws);
  return skipped;
}

namespace {

void print_header(const HERestJob& job, const HmmSet& hs, const EmbeddedTrainer& trainer,
                  Reporter& r) {
  const EmbeddedTrainerOptions& opt = job.train;
  if (r.tracing(1)) {
    std::string up = "HERest  ML Updating: ";
    if (opt.update.trans) up += "Transitions ";
    if (opt.update.means) up += "Means ";
    if (opt.update.vars) up += "Variances ";
    if (opt.update.xform) up += "XForms ";
    if (opt.update.weights && trainer.flat().max_mix > 1) up += "MixWeights ";
    r.print(up + "\n\n ");
    if (job.parallel >= 0) r.printf("Parallel-Mode[%d] ", job.parallel);
    r.printf("System is %s\n", hs.kind == HSetKind::Shared ? "SHARED" : "PLAIN");
    r.printf("%d Logical/%d Physical Models Loaded, VecSize=%d\n", hs.num_logical(),
             hs.num_physical(), hs.opts.vec_size);
    if (!hs.mmfs.empty()) r.printf("%d MMF input files\n", static_cast<int>(hs.mmfs.size()));
  }
  if (opt.prune.init < fb::kNoPrune) {
    if (opt.prune.inc != 0.0)
      r.printf("Pruning-On[%.1f %.1f %.1f]\n", opt.prune.init, opt.prune.inc, opt.prune.limit);
    else
      r.printf("Pruning-On[%.1f]\n", opt.prune.init);
  } else {
    r.print("Pruning-Off\n");
  }
  r.flush();
}

void setup_labels(const HERestJob& job, const Config& cfg, LabelStore& labels) {
  labels.set_options(LabelOptions::from_config(cfg));
  if (!job.label_format.empty()) labels.set_format(job.label_format);
  for (const std::string& m : job.mlfs) labels.add_mlf(m);
  if (!job.label_dir.empty()) labels.set_label_dir(job.label_dir);
  if (job.label_ext) labels.set_label_ext(*job.label_ext);
}

// -r: the models are saved with the kind of the data they were updated
// with: the second data files' (HPARM2's TARGETKIND, if set, when merging
// -p 0).
ParmKind update_kind(const HERestJob& job, const Config& cfg, ParmKind current) {
  const Config c2 = cfg.channel("HPARM2", "HPARM");
  if (job.parallel == 0) {
    const auto k = c2.get_string("HPARM", "TARGETKIND");
    return k ? kind_from_string(*k) : current;
  }
  return read_observations(job.files.at(1), c2).kind & ~ParmKind(HASCOMPX | HASCRCC);
}

}  // namespace

void run_herest(const HERestJob& job, const Config& cfg, Reporter& r) {
  const MmfConfig mcfg = MmfConfig::from_config(cfg);
  // HTK loads the MLFs while reading its options, before the models.
  LabelStore labels;
  if (job.parallel != 0) setup_labels(job, cfg, labels);
  HmmSet hs;
  hs.allow_tee = true;  // HTK loads these sets with tee models allowed
  load_tool_hmm_set(hs, {job.mmf_files, job.hmm_list, job.hmm_dir, job.hmm_ext, &cfg}, mcfg, 2321, r);
  const fb::UpdateFlags& uf = job.train.update;
  if (uf.xform && (uf.trans || uf.means || uf.vars || uf.weights))
    raise(999, "Can only update linear transforms OR model parameters!");
  if (uf.xform && job.parallel == 0) raise(999, "HERest: -u a cannot merge accumulators (-p 0)");
  if (job.adapt.use_input_xform && !uf.xform)
    raise(999, "HERest: input transforms (-a) are supported only with -u a");
  // Not measured against HTK: a set's own input transform under adaptation.
  if (uf.xform && hs.input_xform)
    raise(999, "HERest: -u a on a model set with an input transform (<INPUTXFORM>) is not supported");
  EmbeddedTrainer trainer(hs, job.train, r);
  print_header(job, hs, trainer, r);
  if (uf.xform) {
    run_adapt(job.adapt, hs, trainer, job.train, job.files, labels, cfg, mcfg.save_binary, r);
    return;
  }

  if (job.parallel == 0) {
    for (const std::string& f : job.files)
      trainer.add_accs(read_source_file(f, 7110, "LoadAccs: Can't open file"), f);
  } else {
    const bool pairs = job.two_data_files;
    if (pairs && job.files.size() % 2 != 0)
      raise(2319, "HERest: Must be even num of training files for single pass training");
    const std::optional<FeatureXForm> xf = observation_xform(hs);
    const int skipped =
        accumulate_files(trainer, job.files, labels, cfg, job.threads, r, pairs, xform_ptr(xf));
    if (skipped > 0)
      r.printf(" %d of %d utterances could not be aligned and were skipped\n", skipped,
               static_cast<int>(job.files.size() / (pairs ? 2 : 1)));
  }
  if (job.parallel > 0) {
    write_file_atomic(join_path(job.out_dir, strf("HER%d.acc", job.parallel)), trainer.format_accs(),
                      7111, "GetDumpFile: cannot open acc dump file");
    return;
  }
  // The statistics are opened (so an unwritable -s fails first, as in HTK)
  // but only put in place once the models are saved: a failed save leaves
  // neither.
  std::optional<AtomicFile> stats;
  if (!job.stats_file.empty()) {
    stats.emplace(job.stats_file, 2311, "StatReport: Unable to open stats file");
    stats->write(trainer.format_stats());
  }
  trainer.update(r);
  if (job.two_data_files) hs.opts.parm_kind = update_kind(job, cfg, hs.opts.parm_kind);
  if (r.tracing(1))
    r.printf("Saving hmm's to dir %s\n", job.out_dir.empty() ? "Current" : job.out_dir.c_str());
  r.flush();
  save_hmm_set(hs, job.out_dir, job.out_ext, "", job.binary, mcfg);
  if (stats) stats->commit();
  if (r.tracing(1)) {
    r.printf("Reestimation complete - average log prob per frame = %e\n",
             trainer.total_log_prob() / static_cast<double>(trainer.total_frames()));
    r.printf("     - total frames seen          = %e\n",
             static_cast<double>(trainer.total_frames()));
  }
}

}  // namespace ghtk
