#include "tools/hinit.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {
namespace {

std::string header_text(const HmmSet& hs, const HmmDef& hmm, const HInitJob& job) {
  const SegmentalKMeansOptions& o = job.opt;
  std::string h = strf("%s HMM %s . . . \n", o.uniform ? "Initialising " : "Updating ",
                       job.model_file.c_str());
  h += hmm_profile(hs, hmm);
  h += strf(" SegLab   :  %s\n", job.label.empty() ? "NONE" : job.label.c_str());
  h += strf(" maxIter  :  %d\n", o.max_iter);
  h += strf(" epsilon  :  %f\n", o.epsilon);
  h += strf(" minSeg   :  %d\n", o.min_seg);
  h += " Updating :  ";
  if (o.update & UpMeans) h += "Means ";
  if (o.update & UpVars) h += "Variances ";
  if (o.update & UpMixes) h += "MixWeights/DProbs ";
  if (o.update & UpTrans) h += "TransProbs";
  h += "\n\n - system is ";
  h += hs.kind == HSetKind::Shared ? "SHARED\n" : "PLAIN\n";
  return h;
}

}  // namespace

void run_hinit(const HInitJob& job, Reporter& rep) {
  LoadedModel m = load_trainer_model(job, 2128, 2128, "Initialise", rep);
  if (rep.trace() > 0) {
    rep.print(header_text(m.hs, *m.hmm, job));
    rep.flush();
  }
  SegmentStore segs(m.hs.opts.vec_size);
  load_job_segments(job, m.hs, 2150, m.hmm->num_states - 2, segs, rep);
  if (segs.count() < job.opt.min_seg)
    raise(2121, strf("HInit: Too Few Observation Sequences [%d]", segs.count()));
  if (rep.tracing(1)) rep.printf("%d Observation Sequences Loaded\n", segs.count());
  segmental_kmeans(m.hs, *m.hmm, segs, job.opt, rep);
  if (!job.out_name.empty()) rename_hmm(m.hs, *m.hmm, job.out_name);
  save_tool_hmm_set(m.hs, job.out_dir, "", job.binary, m.mcfg, 2111, "SaveModel: SaveHMMSet failed");
  if (rep.tracing(1))
    rep.printf("Output written to directory %s\n",
               job.out_dir.empty() ? "current" : job.out_dir.c_str());
}

}  // namespace ghtk
