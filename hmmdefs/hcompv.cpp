#include "hmmdefs/hcompv.h"

#include "hmmdefs/hinit_outp.h"
#include "hmmdefs/hinit_setup.h"
#include "hmmdefs/likelihood.h"
#include "hmmdefs/mmf.h"
#include "htkio/error.h"
#include "htkio/files.h"
#include "htkio/strings.h"

namespace ghtk {

void GlobalStats::add(const float* x) {
  ++n_;
  for (size_t i = 0; i < sum_.size(); ++i) {
    const float v = x[i];
    sum_[i] += v;
    sq_[i] += v * v;
  }
}

void GlobalStats::finish(float min_var, std::vector<float>& mean, std::vector<float>& var) const {
  if (n_ < 2) raise(2021, strf("CalcCovs: Only %ld speech frames accumulated", n_));
  const float n = float(n_);
  mean.resize(sum_.size());
  var.resize(sum_.size());
  for (size_t i = 0; i < sum_.size(); ++i) mean[i] = sum_[i] / n;
  for (size_t i = 0; i < sum_.size(); ++i) {
    const float v = sq_[i] / n - mean[i] * mean[i];
    var[i] = v > min_var ? v : min_var;
  }
}

std::string format_var_floors(const std::vector<float>& var, const std::vector<int>& swidth,
                              float scale) {
  std::string out;
  size_t k = 0;
  for (size_t s = 0; s < swidth.size(); ++s) {
    out += strf("~v varFloor%d\n<Variance> %d\n", int(s + 1), swidth[s]);
    for (int i = 0; i < swidth[s]; ++i, ++k) out += strf(" %e", double(var[k] * scale));
    out += "\n";
  }
  return out;
}

void run_hcompv(const HCompVJob& job, Reporter& rep) {
  LoadedModel m = load_trainer_model(job, 2030, "Initialise", rep);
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
  GlobalStats stats(dim);
  SegmentSource src{job.config, job.labels, job.label};
  DataCheck check{hs.opts.parm_kind, dim, job.model_file, 2050, true};
  for (const std::string& f : job.data_files)
    visit_segments(
        f, src, check, [](const SegmentSpan&) { return true; },
        [&](const float* rows, int n) {
          for (int t = 0; t < n; ++t) stats.add(rows + size_t(t) * dim);
        });
  std::vector<float> mean, var;
  stats.finish(job.min_var, mean, var);
  if (rep.tracing(1)) {
    rep.printf("%ld speech frames accumulated\n", stats.count());
    rep.printf("Updating HMM %sCovariances\n", job.update_means ? "Means and " : "");
  }
  const std::vector<int> off = stream_offsets(hs.opts.swidth);
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (size_t s = 0; s < hmm.state(j).streams.size(); ++s)
      for (MixtureElem& me : hmm.state(j).streams[s].mix) {
        const int w = hs.opts.swidth[s];
        if (job.update_means)
          me.pdf->mean->v.assign(mean.begin() + off[s], mean.begin() + off[s] + w);
        me.pdf->var->v.assign(var.begin() + off[s], var.begin() + off[s] + w);
      }
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (StreamElem& se : hmm.state(j).streams)
      for (MixtureElem& me : se.mix)
        if (me.weight > MINMIX) fix_diag_gconst(*me.pdf);
  if (!job.out_name.empty()) rename_hmm(hs, hmm, job.out_name);
  save_hmm_set(hs, job.out_dir, "", "", job.binary, m.mcfg);
  if (rep.tracing(1))
    rep.printf("Output written to directory %s\n",
               job.out_dir.empty() ? "./" : job.out_dir.c_str());
  if (job.floor_scale > 0.0f) {
    const std::string path = join_path(job.out_dir, "vFloors");
    write_file_atomic(path, format_var_floors(var, hs.opts.swidth, job.floor_scale), 2011);
    if (rep.tracing(1)) rep.printf("Var floor macros output to file %s\n", path.c_str());
  }
}

}  // namespace ghtk
