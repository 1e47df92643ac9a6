// HERest: embedded Baum-Welch re-estimation of a set of HMMs (HTK 3.4.1
// compatible), with HTK's parallel mode (-p) and, beyond HTK, threads (-N).
#include <string>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/herest.h"

using namespace ghtk;

namespace {

ToolSpec herest_spec() {
  return {"HERest",
          "HERest [options] hmmList dataFiles...",
          {{'a', "", "", "Use an input linear transform", "off"},
           {'c', "f", "f", "Mixture pruning threshold", "10.0"},
           {'d', "s", "s", "dir to find hmm definitions", "current"},
           {'h', "s", "s", "set output speaker name pattern", "*.%%%"},
           {'l', "i", "N", "set max files per speaker", "off"},
           {'m', "i", "N", "set min examples needed per model", "3"},
           {'o', "s", "s", "extension for new hmm files", "as src"},
           {'p', "i", "N", "set parallel mode to N", "off"},
           {'r', "", "", "Enable Single Pass Training using two parameterisations", "off"},
           {'s', "s", "s", "print statistics to file s", "off"},
           {'t', "f|ff", "f [i l]", "set pruning to f [inc limit]", "inf"},
           {'u', "s", "tmvw", "update t)rans m)eans v)ars w)ghts", "tmvw"},
           {'v', "f", "f", "set minimum variance to f", "0.0"},
           {'w', "f", "f", "set mix weight floor to f*MINMIX", "0.0"},
           {'x', "s", "s", "extension for hmm files", "none"},
           {'z', "s", "s", "Save all xforms to TMF file s", "TMF"},
           {'J', "s|s", "dir [ext]", "Set input transform (and base class) dir [ext]", "none"},
           {'K', "s|s", "dir [ext]", "Set output transform dir [ext]", "none"},
           {'E', "s|s", "dir [ext]", "Set parent transform dir [ext] (not supported)", "none"},
           standard_option('B'), standard_option('F'), standard_option('G'), standard_option('H'),
           standard_option('I'), standard_option('L'), standard_option('M'), standard_option('T'),
           standard_option('X'), thread_option()},
          2319,
          "\n -N n or NUMTHREADS = n (not in HTK) runs the accumulation on n threads; the models\n"
          " written are the same\n"
          " bytes for any N, and -p N accumulator files merged with -p 0 give the same\n"
          " models as one run over all the data (the exact format of GraspHTK).\n"
          " With HEREST: ACCFORMAT = HTK the -p N files are HTK's (single precision,\n"
          " HTRAIN: BINARYACCFORMAT as HTK); -p 0 reads both kinds.\n"
          " -r reads the data files in pairs: the first of each through the config channel\n"
          " HPARM1 (alignment), the second through HPARM2 (the statistics).\n"};
}

// -J -K -E -h -z -a: the transforms of -u a (HTK's XFInfo). Parent
// transforms (-E) are not supported.
void adapt_options(Args& a, AdaptJob& j) {
  for (const OptionValue* o : a.all('J')) {
    j.xform_dirs.push_back(o->values[0]);
    if (o->values.size() < 2) continue;
    if (j.in_ext) raise(2319, "HERest: only one input transform extension may be specified");
    j.in_ext = o->values[1];
  }
  if (const OptionValue* k = a.last('K')) {
    j.out_dir = k->values[0];
    if (k->values.size() > 1) j.out_ext = k->values[1];
  }
  if (!a.options().empty()) {
    const char last = a.options().back().letter;
    if (last == 'J' || last == 'K' || last == 'E')
      raise(2319, strf("HERest: cannot have -%c as the last option", last));
  }
  if (a.has('h')) j.speaker_mask = a.str('h');
  if (a.has('z')) j.tmf = a.str('z');
  j.use_input_xform = a.has('a');
  if (a.has('E'))
    raise(2319, "HERest: parent transforms (-E) are not supported");
}

HERestJob herest_job(Args& a) {
  if (a.has('F')) a.config().set("HPARM", "SOURCEFORMAT", a.str('F'));  // HTK's -F
  const Config& cfg = a.config();
  HERestJob job;
  EmbeddedTrainerOptions& opt = job.train;
  opt = EmbeddedTrainerOptions::from_config(cfg);
  if (a.has('c')) opt.prune.min_frwd = a.checked_real('c', 0.0, 1000.0);
  if (a.has('t')) {
    const OptionValue* t = a.last('t');
    opt.prune.init = a.checked_real('t', 0.0, 1.0e20);
    if (t->values.size() >= 3) {
      opt.prune.inc = a.real('t', 1);
      opt.prune.limit = a.real('t', 2);
    } else {
      opt.prune.limit = opt.prune.init;
    }
  }
  if (a.has('u')) opt.update = parse_update_flags(a.str('u'));
  if (a.has('v')) opt.min_var = a.checked_real('v', 0.0, 10.0);
  if (a.has('w')) opt.mix_weight_floor = MINMIX * a.checked_real('w', 0.0, 10000.0);
  if (a.has('m')) opt.min_examples = static_cast<int>(a.checked_int('m', 0, 1000));
  job.threads = thread_count(a, 1024);
  if (a.has('p')) job.parallel = static_cast<int>(a.checked_int('p', 0, 500));
  if (a.has('l')) job.adapt.max_speaker_utts = static_cast<int>(a.checked_int('l', 0, 0100000));
  adapt_options(a, job.adapt);
  job.two_data_files = a.has('r');
  job.binary = a.has('B') || cfg.bool_or("HEREST", "SAVEBINARY", MmfConfig::from_config(cfg).save_binary);

  if (a.positional().empty()) raise(2319, "HERest: file name of vocabulary list expected");
  if (a.positional().size() < 2) raise(2319, "HERest: data file name expected");
  job.files = a.take_positional();
  job.hmm_list = job.files.front();
  job.files.erase(job.files.begin());
  for (const OptionValue* h : a.all('H')) job.mmf_files.push_back(h->values[0]);
  job.hmm_dir = a.str_or('d', "");
  job.hmm_ext = a.str_or('x', "");
  for (const OptionValue* i : a.all('I')) job.mlfs.push_back(i->values[0]);
  job.label_format = a.str_or('G', "");
  job.label_dir = a.str_or('L', "");
  if (a.has('X')) job.label_ext = a.str('X');
  job.stats_file = a.str_or('s', "");
  job.out_dir = a.str_or('M', "");
  job.out_ext = a.str_or('o', "");
  return job;
}

}  // namespace

int main(int argc, char** argv) {
  return run_tool(argc, argv, herest_spec(), [](Args& a, Reporter& r) {
    run_herest(herest_job(a), a.config(), r);
    return 0;
  });
}
