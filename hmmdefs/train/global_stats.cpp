#include "hmmdefs/train/global_stats.h"

#include "hmmdefs/train/segment_outp.h"
#include "hmmdefs/train/segment_training.h"
#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

void GlobalStats::add(const float* x) {
  ++n_;
  float* sq = sq_.data();
  for (int i = 0; i < dim_; ++i) {
    const float v = x[i];
    sum_[i] += v;
    if (!full_) {
      sq[i] += v * v;
    } else {
      for (int j = 0; j < i; ++j) sq[i * (i + 1) / 2 + j] += v * x[j];
      sq[i * (i + 1) / 2 + i] += v * v;
    }
  }
}

void GlobalStats::finish(float min_var, std::vector<float>& mean, std::vector<float>& cov) const {
  if (n_ < 2) raise(2021, strf("CalcCovs: Only %ld speech frames accumulated", n_));
  const float n = float(n_);
  mean.resize(dim_);
  cov.resize(sq_.size());
  for (int i = 0; i < dim_; ++i) mean[i] = sum_[i] / n;
  for (int i = 0; i < dim_; ++i) {
    if (!full_) {
      const float v = sq_[i] / n - mean[i] * mean[i];
      cov[i] = v > min_var ? v : min_var;
      continue;
    }
    for (int j = 0; j <= i; ++j) {
      const float v = sq_[i * (i + 1) / 2 + j] / n - mean[i] * mean[j];
      cov[i * (i + 1) / 2 + j] = (i != j || v > min_var) ? v : min_var;
    }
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
  const std::vector<int>& sw = hs.opts.swidth;
  const std::vector<int> off = stream_offsets(sw);
  const int S = int(sw.size());
  // A stream with any FULLC Gaussian gets a full covariance.
  std::vector<GlobalStats> stats;
  for (int s = 0; s < S; ++s) {
    bool full = false;
    for (int j = 1; j + 1 < hmm.num_states; ++j)
      for (const MixtureElem& me : hmm.state(j).streams[s].mix)
        full = full || me.pdf->ckind == CovKind::Full;
    stats.emplace_back(sw[s], full);
  }
  SegmentSource src{job.config, job.labels, job.label};
  DataCheck check{hs.opts.parm_kind, dim, job.model_file, 2050, true};
  for (const std::string& f : job.data_files)
    visit_segments(
        f, src, check, [](const SegmentSpan&) { return true; },
        [&](const float* rows, int n) {
          for (int t = 0; t < n; ++t)
            for (int s = 0; s < S; ++s) stats[s].add(rows + size_t(t) * dim + off[s]);
        });
  std::vector<std::vector<float>> mean(S), cov(S), inv(S);
  std::vector<float> floor_base;  // the variances the floors scale
  for (int s = 0; s < S; ++s) {
    stats[s].finish(job.min_var, mean[s], cov[s]);
    if (stats[s].full()) {
      TriMat t;
      t.n = sw[s];
      t.v = cov[s];
      cov_invert(t);
      inv[s] = t.v;
      for (int k = 0; k < sw[s]; ++k) floor_base.push_back(cov[s][k * (k + 1) / 2 + k]);
    } else {
      floor_base.insert(floor_base.end(), cov[s].begin(), cov[s].end());
    }
  }
  if (rep.tracing(1)) {
    rep.printf("%ld speech frames accumulated\n", stats[0].count());
    rep.printf("Updating HMM %sCovariances\n", job.update_means ? "Means and " : "");
  }
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (int s = 0; s < S; ++s)
      for (MixtureElem& me : hmm.state(j).streams[s].mix) {
        MixPdf& mp = *me.pdf;
        if (job.update_means) mp.mean->v = mean[s];
        if (mp.ckind == CovKind::Full) {
          mp.inv->v = inv[s];
        } else if (stats[s].full()) {
          // HTK copies the diagonal of the inverse here.
          for (int k = 0; k < sw[s]; ++k) mp.var->v[k] = inv[s][k * (k + 1) / 2 + k];
        } else {
          mp.var->v = cov[s];
        }
      }
  for (int j = 1; j + 1 < hmm.num_states; ++j)
    for (StreamElem& se : hmm.state(j).streams)
      for (MixtureElem& me : se.mix)
        if (me.weight > MINMIX) fix_mix_gconst(*me.pdf);
  if (!job.out_name.empty()) rename_hmm(hs, hmm, job.out_name);
  save_hmm_set(hs, job.out_dir, "", "", job.binary, m.mcfg);
  if (rep.tracing(1))
    rep.printf("Output written to directory %s\n",
               job.out_dir.empty() ? "./" : job.out_dir.c_str());
  if (job.floor_scale > 0.0f) {
    const std::string path = join_path(job.out_dir, "vFloors");
    write_file_atomic(path, format_var_floors(floor_base, sw, job.floor_scale), 2011);
    if (rep.tracing(1)) rep.printf("Var floor macros output to file %s\n", path.c_str());
  }
}

}  // namespace ghtk
