#include "tools/hcompv.h"

#include "hmmdefs/train/cepstral_norm.h"
#include "hmmdefs/train/global_stats.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/progress.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {

void run_hcompv(const HCompVJob& job, Reporter& rep) {
  LoadedModel m = load_trainer_model(job, 2028, 2030, "Initialise", rep);
  HmmSet& hs = m.hs;
  HmmDef& hmm = *m.hmm;
  if (rep.tracing(1)) {
    rep.print("Calculating Fixed Variance\n");
    rep.printf("  HMM Prototype: %s\n", job.model_file.c_str());
    rep.printf("  Segment Label: %s\n", job.label.empty() ? "None" : job.label.c_str());
    rep.printf("  Num Streams  : %d\n", hs.opts.num_streams());
    rep.printf("  UpdatingMeans: %s\n", job.update_means ? "Yes" : "No");
    rep.printf("  Target Direct: %s\n", job.out_dir.empty() ? "Current" : job.out_dir.c_str());
    rep.flush();
  }
  const int dim = hs.opts.vec_size;
  StreamStats stats(hs, hmm);
  const std::optional<FeatureXForm> xf = observation_xform(hs);
  SegmentSource src{job.config, job.labels, job.label, xform_ptr(xf)};
  DataCheck check{hs.opts.parm_kind, dim, job.model_file, 2050, true, hs.opts.swidth};
  ProgressLine progress(rep.tool(), static_cast<long>(job.data_files.size()), {&rep});
  for (const std::string& f : job.data_files)
    progress.file_done(visit_segments(
        f, src, check, [](const SegmentSpan&) { return true; },
        [&](const float* rows, int n) {
          for (int t = 0; t < n; ++t) stats.add(rows + size_t(t) * dim);
        }));
  const std::vector<float> floor_base = stats.apply(hmm, job.update_means, job.min_var);
  if (rep.tracing(1)) {
    rep.printf("%ld speech frames accumulated\n", stats.count());
    rep.printf("Updating HMM %sCovariances\n", job.update_means ? "Means and " : "");
  }
  if (!job.out_name.empty()) rename_hmm(hs, hmm, job.out_name);
  save_tool_hmm_set(hs, job.out_dir, "", job.binary, m.mcfg, 2011, "SaveModel: SaveHMMSet failed");
  if (rep.tracing(1))
    rep.printf("Output written to directory %s\n",
               job.out_dir.empty() ? "./" : job.out_dir.c_str());
  if (job.floor_scale > 0.0f) {
    const std::string path = join_path(job.out_dir, "vFloors");
    write_file_atomic(path, format_var_floors(floor_base, hs.opts.swidth, job.floor_scale), 2011,
                      "PutVFloor: cannot create");
    if (rep.tracing(1)) rep.printf("Var floor macros output to file %s\n", path.c_str());
  }
}

void run_hcompv_cmv(const CmvJob& job, Reporter& rep) {
  const char* title = cmv_banner(job.flags);
  if (!title) {
    rep.printf("\n  HCompV: ReportOutput: Unrecognisable output flag setting: %s\n",
               job.flags.c_str());
    rep.flush();
    raise(2019, strf("HCompV: ReportOutput: Unrecognisable output flag setting: %s\n",
                     job.flags.c_str()));
  }
  rep.printf("\n  HCompV: %s ......\n\n", title);
  rep.flush();
  CmvAccumulator acc;
  const std::optional<FeatureXForm> xf = observation_xform(*job.config);  // MATTRANFN
  std::string kind;
  int dim = 0;
  ProgressLine progress(rep.tool(), static_cast<long>(job.data_files.size()), {&rep});
  for (const std::string& f : job.data_files) {
    std::string spk;
    if (!mask_match(job.speaker_mask, f, &spk))
      raise(2039,
            strf("HCompV: AccGenUtt: speaker pattern matching failure on file: %s\n", f.c_str()));
    const Observations obs = read_observations(f, *job.config, 2050, "LoadFile", xform_ptr(xf));
    if (has(obs.kind, HASZEROM) && job.flags.find('m') != std::string::npos)
      rep.warning(2021, "HCompV: AccGenUtt: qualifier _Z not appropriate when calculating means!\n");
    if (obs.dim() != dim) {
      dim = obs.dim();
      rep.printf("Target observation vector size set to %d ......\n", dim);
      rep.flush();
    }
    kind = kind_to_string(obs.kind);
    acc.add(spk, obs);
    progress.file_done(obs.frames());
  }
  // Every name is made (and every mask checked) before anything is written.
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& spk : acc.speakers()) {
    std::string dir = job.out_dir;
    if (!job.path_mask.empty()) {
      std::string sub;
      if (!mask_match(job.path_mask, spk, &sub))
        raise(2039, strf("HCompV: ExportNMV: path pattern matching failure on speaker: %s\n",
                         spk.c_str()));
      dir = join_path(dir, sub);
    }
    files.emplace_back(join_path(dir, spk), acc.format(spk, kind, job.flags));
  }
  for (const auto& [path, text] : files) write_file_atomic(path, text, 2011);
}

}  // namespace ghtk
