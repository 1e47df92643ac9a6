#include "tools/herest.h"

#include <exception>
#include <memory>
#include <optional>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/files.h"
#include "htkio/base/ordered_parallel.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"

namespace ghtk {

int accumulate_files(EmbeddedTrainer& trainer, const std::vector<std::string>& files,
                     const LabelStore& labels, const Config& cfg, int threads, Reporter& rep) {
  std::vector<std::unique_ptr<EmbeddedTrainer::Workspace>> spaces;
  for (int w = 0; w < worker_count(files.size(), threads); ++w)
    spaces.push_back(trainer.make_workspace());
  struct Item {
    const std::string* file = nullptr;
    Transcription labels;
    std::exception_ptr label_error;
    std::string log;
    bool skipped = false;
  };
  int skipped = 0;
  run_in_order<Item>(
      files.size(), threads,
      // HTK's MLF search remembers where its last hit was, so transcriptions
      // are looked up in file order.
      [&](size_t i, Item& it) {
        it.file = &files[i];
        try {
          it.labels = labels.load_for(files[i]);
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
        const Observations obs = read_observations(file, cfg);
        it.skipped = !trainer.accumulate(*spaces[w], models, obs, file, r);
      },
      [&](Item& it) {
        rep.print(it.log);
        rep.flush();
        if (it.skipped) ++skipped;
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

}  // namespace

void run_herest(const HERestJob& job, const Config& cfg, Reporter& r) {
  const MmfConfig mcfg = MmfConfig::from_config(cfg);
  HmmSet hs;
  hs.allow_tee = true;  // HTK loads these sets with tee models allowed
  for (const std::string& h : job.mmf_files) add_mmf(hs, h);
  make_hmm_set(hs, job.hmm_list);
  load_hmm_set(hs, job.hmm_dir, job.hmm_ext, mcfg, &r);
  EmbeddedTrainer trainer(hs, job.train, r);
  print_header(job, hs, trainer, r);

  if (job.parallel == 0) {
    for (const std::string& f : job.files) trainer.add_accs(read_file(f, 7110, "LoadAccs"), f);
  } else {
    LabelStore labels;
    setup_labels(job, cfg, labels);
    const int skipped = accumulate_files(trainer, job.files, labels, cfg, job.threads, r);
    if (skipped > 0)
      r.printf(" %d of %d utterances could not be aligned and were skipped\n", skipped,
               static_cast<int>(job.files.size()));
  }
  if (job.parallel > 0) {
    write_file_atomic(join_path(job.out_dir, strf("HER%d.acc", job.parallel)), trainer.format_accs(),
                      7111);
    return;
  }
  // The statistics are opened (so an unwritable -s fails first, as in HTK)
  // but only put in place once the models are saved: a failed save leaves
  // neither.
  std::optional<AtomicFile> stats;
  if (!job.stats_file.empty()) {
    stats.emplace(job.stats_file, 2311);
    stats->write(trainer.format_stats());
  }
  trainer.update(r);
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
