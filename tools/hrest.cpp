#include "tools/hrest.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {
namespace {

std::string header_text(const HmmSet& hs, const HmmDef& hmm, const HRestJob& job,
                        unsigned update) {
  const SegmentBaumWelchOptions& o = job.opt;
  std::string h = strf("Reestimating HMM %s . . . \n", job.model_file.c_str());
  h += hmm_profile(hs, hmm);
  h += strf(" SegLab   :  %s\n", job.label.empty() ? "NONE" : job.label.c_str());
  h += strf(" MaxIter  :  %d\n", o.max_iter);
  h += strf(" Epsilon  :  %f\n", o.epsilon);
  h += " Updating :  ";
  if (update & UpTrans) h += "Transitions ";
  if (update & UpMeans) h += "Means ";
  if (update & UpVars) h += "Variances ";
  // HTK's header never lists MixWeights: it tests the mixture count
  // before counting the mixtures.
  h += "\n\n - system is ";
  h += hs.kind == HSetKind::Shared ? "SHARED\n" : "PLAIN\n";
  return h;
}

}  // namespace

void run_hrest(const HRestJob& job, Reporter& rep) {
  LoadedModel m = load_trainer_model(job, 2128, 2228, "Initialise1", rep);
  SegmentBaumWelchOptions opt = job.opt;
  // HTK updates shared (~m, ~s) Gaussians only through HERest.
  if (m.hs.kind != HSetKind::Plain) opt.update &= ~unsigned(UpMeans | UpVars);
  if (rep.tracing(1)) {
    rep.print(header_text(m.hs, *m.hmm, job, opt.update));
    rep.flush();
  }
  SegmentStore segs(m.hs.opts.vec_size);
  load_job_segments(job, m.hs, 2250, opt.reject_short ? m.hmm->num_states - 2 : 1, segs, rep);
  if (segs.count() < opt.min_seg)
    raise(2221, strf("HRest: Too Few Training Examples [%d]", segs.count()));
  if (rep.tracing(1))
    rep.printf("%d Examples loaded, Max length = %d, Min length = %d\n", segs.count(),
               segs.max_length(), segs.min_length());
  segment_baum_welch(m.hs, *m.hmm, segs, opt, rep);
  save_tool_hmm_set(m.hs, job.out_dir, "", job.binary, m.mcfg, 2211, "HRest: SaveHMMSet failed");
}

}  // namespace ghtk
