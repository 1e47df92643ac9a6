// HInit: initialise one HMM from labelled segments by uniform segmentation
// and Viterbi segmental k-means (HTK 3.4.1 compatible).
#include "bin/train_args.h"
#include "tools/hinit.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HInit",
                "HInit [options] hmmFile trainFiles...",
                {{'e', "f", "f", "Set convergence factor epsilon", "1.0E-4"},
                 {'i', "i", "N", "Set max iterations to N", "20"},
                 {'l', "s", "s", "Set segment label to s", "none"},
                 {'m', "i", "N", "Set min segments needed", "3"},
                 {'n', "", "", "Update hmm (suppress uniform seg)", "off"},
                 {'o', "s", "fn", "Store new hmm def in fn (name only)", "outDir/srcfn"},
                 {'u', "s", "mvwt", "Update m)eans v)ars w)ghts t)rans", "mvwt"},
                 {'v', "f", "f", "Set minimum variance to f", "1.0E-2"},
                 {'w', "f", "f", "set mix wt/disc prob floor to f", "0.0"},
                 standard_option('B'), standard_option('F'), standard_option('G'),
                 standard_option('H'), standard_option('I'), standard_option('L'),
                 standard_option('M'), standard_option('T'), standard_option('X')},
                2119, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    HInitJob job;
    SegmentalKMeansOptions& o = job.opt;
    const Config& cfg = a.config();
    if (a.has('e')) o.epsilon = float(a.checked_real('e', 0.0, 1.0));
    if (a.has('i')) o.max_iter = int(a.checked_int('i', 0, 100));
    if (a.has('m')) o.min_seg = int(a.checked_int('m', 1, 1000));
    if (a.has('n')) o.uniform = false;
    if (a.has('u')) o.update = parse_init_update_flags(a.str('u'), 2120);
    if (a.has('v')) o.min_var = float(a.checked_real('v', 0.0, 10.0));
    if (a.has('w')) a.checked_real('w', 0.0, 10000.0);  // floors discrete probabilities only
    o.cluster.max_iter = int(cfg.int_or("HTRAIN", "MAXCLUSTITER", o.cluster.max_iter));
    o.cluster.min_size = int(cfg.int_or("HTRAIN", "MINCLUSTSIZE", o.cluster.min_size));
    r.set_trace(int(cfg.int_or("HINIT", "TRACE", r.trace())));
    if (a.has('T')) r.set_trace(int(a.checked_int('T', 0, 01777)));
    LabelStore labels;
    fill_train_job(a, job, labels, 2119, "HInit: source HMM file name expected",
                   "HInit: training data file name expected");
    run_hinit(job, r);
    return 0;
  });
}
