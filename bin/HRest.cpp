// HRest: Baum-Welch re-estimation of one HMM on its labelled segments
// (HTK 3.4.1 compatible).
#include "bin/train_args.h"
#include "tools/hrest.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HRest",
                "HRest [options] hmmFile trainFiles...",
                {{'e', "f", "f", "Set convergence factor epsilon", "1.0E-4"},
                 {'i', "i", "N", "Set max iterations to N", "20"},
                 {'l', "s", "s", "Set segment label to s", "none"},
                 {'m', "i", "N", "Set min segments needed", "3"},
                 {'t', "", "", "Disable short segment rejection", "on"},
                 {'u', "s", "tmvw", "Update t)rans m)eans v)ars w)ghts", "tmvw"},
                 {'v', "f", "f", "Set minimum variance to f", "0.0"},
                 {'c', "f", "f", "Tied Mixture pruning threshold", "10.0"},
                 {'w', "f", "f", "Set mix wt floor to f x MINMIX", "0.0"},
                 standard_option('B'), standard_option('F'), standard_option('G'),
                 standard_option('H'), standard_option('I'), standard_option('L'),
                 standard_option('M'), standard_option('T'), standard_option('X')},
                2219, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    HRestJob job;
    SegmentBaumWelchOptions& o = job.opt;
    const Config& cfg = a.config();
    if (a.has('e')) o.epsilon = float(a.checked_real('e', 0.0, 1.0));
    if (a.has('i')) o.max_iter = int(a.checked_int('i', 1, 100));
    if (a.has('m')) o.min_seg = int(a.checked_int('m', 1, 1000));
    if (a.has('t')) o.reject_short = false;
    if (a.has('u')) o.update = parse_init_update_flags(a.str('u'), 2220);
    if (a.has('v')) o.min_var = float(a.checked_real('v', 0.0, 100.0));
    if (a.has('c')) a.checked_real('c', 0.0, 1000.0);  // tied-mixture systems only
    if (a.has('w')) o.mix_floor = float(MINMIX * a.checked_real('w', 0.0, 10000.0));
    o.v_defunct = float(cfg.float_or("HREST", "VDEFUNCT", 0.0));
    r.set_trace(int(cfg.int_or("HREST", "TRACE", r.trace())));
    if (a.has('T')) r.set_trace(int(a.checked_int('T', 0, 0100000)));
    job.binary = cfg.bool_or("HREST", "SAVEBINARY", false);
    LabelStore labels;
    fill_train_job(a, job, labels, 2219, "HRest: source HMM file name expected",
                   "HRest: training data file name expected");
    run_hrest(job, r);
    return 0;
  });
}
