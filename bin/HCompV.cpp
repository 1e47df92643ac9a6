// HCompV: global mean and variance of training data into a prototype HMM,
// and variance floor macros (HTK 3.4.1 compatible).
#include "bin/train_args.h"
#include "htkio/base/error.h"
#include "tools/hcompv.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{"HCompV",
                "HCompV [options] [hmmFile] trainFiles...",
                {{'c', "s", "dir", "Set output directiry for CMV", "none"},
                 {'f', "f", "f", "Output vFloor as f * global var", "none"},
                 {'k', "s", "s", "spkr pattern for CMV", "none"},
                 {'l', "s", "s", "Set segment label to s", "none"},
                 {'m', "", "", "Update means", "off"},
                 {'o', "s", "fn", "Store new hmm def in fn (name only)", "outDir/srcfn"},
                 {'p', "s", "s", "path pattern for CMV", "none"},
                 {'q', "s", "nmv", "output type flags for CMV", "m"},
                 {'v', "f", "f", "Set minimum variance to f", "0.0"},
                 standard_option('B'), standard_option('F'), standard_option('G'),
                 standard_option('H'), standard_option('I'), standard_option('L'),
                 standard_option('M'), standard_option('T'), standard_option('X')},
                2019, ""};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    if (a.has('c')) {
      CmvJob cmv;
      cmv.data_files = a.positional();
      cmv.config = &a.config();
      cmv.out_dir = a.str('c');
      cmv.speaker_mask = a.str_or('k', "");
      cmv.path_mask = a.str_or('p', "");
      cmv.flags = a.str_or('q', "m");
      if (a.has('k') && cmv.speaker_mask.find('%') == std::string::npos)
        raise(2019, "HCompV: Speaker mask invalid");
      if (a.has('p') && cmv.path_mask.find('%') == std::string::npos)
        raise(2019, "HCompV: Path mask invalid");
      if (cmv.data_files.empty()) raise(2019, "HCompV: Training data file name expected");
      run_hcompv_cmv(cmv, r);
      return 0;
    }
    HCompVJob job;
    const Config& cfg = a.config();
    job.update_means = a.has('m') || cfg.bool_or("HCOMPV", "UPDATEMEANS", false);
    job.binary = a.has('B') || cfg.bool_or("HCOMPV", "SAVEBINARY", false);
    job.min_var = float(cfg.float_or("HCOMPV", "MINVARFLOOR", 0.0));
    if (a.has('v')) job.min_var = float(a.checked_real('v', 0.0, 100.0));
    if (a.has('f')) job.floor_scale = float(a.checked_real('f', 0.0, 100.0));
    r.set_trace(int(cfg.int_or("HCOMPV", "TRACE", r.trace())));
    if (a.has('T')) r.set_trace(int(a.checked_int('T', 0, 077)));
    LabelStore labels;
    fill_train_job(a, job, labels, 2019, "HCompV: Source HMM file name expected",
                   "HCompV: Training data file name expected");
    run_hcompv(job, r);
    return 0;
  });
}
