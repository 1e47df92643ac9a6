// HERest: embedded Baum-Welch re-estimation of a set of HMMs (HTK 3.4.1
// compatible), with HTK's parallel mode (-p) and, beyond HTK, threads (-j).
#include <string>
#include <vector>

#include "hmmdefs/train/embedded_trainer.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/labels/label.h"
#include "htkio/base/strings.h"

using namespace ghtk;

int main(int argc, char** argv) {
  ToolSpec spec{
      "HERest",
      "HERest [options] hmmList dataFiles...",
      {{'c', "f", "f", "Mixture pruning threshold", "10.0"},
       {'d', "s", "s", "dir to find hmm definitions", "current"},
       {'j', "i", "N", "threads for accumulation", "1"},
       {'m', "i", "N", "set min examples needed per model", "3"},
       {'o', "s", "s", "extension for new hmm files", "as src"},
       {'p', "i", "N", "set parallel mode to N", "off"},
       {'s', "s", "s", "print statistics to file s", "off"},
       {'t', "f|ff", "f [i l]", "set pruning to f [inc limit]", "inf"},
       {'u', "s", "tmvw", "update t)rans m)eans v)ars w)ghts", "tmvw"},
       {'v', "f", "f", "set minimum variance to f", "0.0"},
       {'w', "f", "f", "set mix weight floor to f*MINMIX", "0.0"},
       {'x', "s", "s", "extension for hmm files", "none"},
       standard_option('B'), standard_option('F'), standard_option('G'), standard_option('H'),
       standard_option('I'), standard_option('L'), standard_option('M'), standard_option('T'),
       standard_option('X')},
      2319,
      "\n -j N (not in HTK) runs the accumulation on N threads; the models written are the same\n"
      " bytes for any N, and -p N accumulator files merged with -p 0 give the same\n"
      " models as one run over all the data (the exact format of GraspHTK).\n"
      " With HEREST: ACCFORMAT = HTK the -p N files are HTK's (single precision,\n"
      " HTRAIN: BINARYACCFORMAT as HTK); -p 0 reads both kinds.\n"};
  return run_tool(argc, argv, spec, [](Args& a, Reporter& r) {
    HERestOptions opt;
    if (a.has('F')) a.config().set("HPARM", "SOURCEFORMAT", a.str('F'));  // HTK's -F
    const Config& cfg = a.config();
    for (const char* mod : {"HFWDBKWD", "HFB"}) {  // HFB's configuration, as HTK reads it
      if (auto v = cfg.get_float(mod, "PRUNEINIT")) opt.prune.init = *v;
      if (auto v = cfg.get_float(mod, "PRUNEINC")) opt.prune.inc = *v;
      if (auto v = cfg.get_float(mod, "PRUNELIM")) opt.prune.limit = *v;
      if (auto v = cfg.get_float(mod, "MINFORPROB")) opt.prune.min_frwd = *v;
    }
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
    if (a.has('j')) opt.threads = static_cast<int>(a.checked_int('j', 1, 1024));
    if (auto f = cfg.get_string("HEREST", "ACCFORMAT")) {
      const std::string v = to_upper(*f);
      if (v != "HTK" && v != "EXACT")
        raise(2319, "HERest: ACCFORMAT must be HTK or EXACT, not " + *f);
      opt.htk_acc_files = v == "HTK";
    }
    opt.acc_format.binary = cfg.bool_or("HTRAIN", "BINARYACCFORMAT", true);
    opt.acc_format.totals_binary = cfg.bool_or("HEREST", "BINARYACCFORMAT", true);
    opt.acc_format.natural_write = cfg.bool_or("HTRAIN", "NATURALWRITEORDER", false);
    opt.acc_format.natural_read = cfg.bool_or("HTRAIN", "NATURALREADORDER", false);
    const int par_mode = a.has('p') ? static_cast<int>(a.checked_int('p', 0, 500)) : -1;
    MmfConfig mcfg = MmfConfig::from(cfg);
    const bool binary = a.has('B') || cfg.bool_or("HEREST", "SAVEBINARY", mcfg.save_binary);

    if (a.positional().empty()) raise(2319, "HERest: file name of vocabulary list expected");
    if (a.positional().size() < 2) raise(2319, "HERest: data file name expected");
    const std::string list = a.positional()[0];
    const std::vector<std::string> files(a.positional().begin() + 1, a.positional().end());

    HmmSet hs;
    hs.allow_tee = true;  // HTK loads these sets with tee models allowed
    for (const OptionValue* h : a.all('H')) add_mmf(hs, h->values[0]);
    make_hmm_set(hs, list);
    load_hmm_set(hs, a.str_or('d', ""), a.str_or('x', ""), mcfg, &r);
    Trainer trainer(hs, opt, r);

    if (r.tracing(1)) {
      std::string up = "HERest  ML Updating: ";
      if (opt.update.trans) up += "Transitions ";
      if (opt.update.means) up += "Means ";
      if (opt.update.vars) up += "Variances ";
      if (opt.update.weights && trainer.flat().max_mix > 1) up += "MixWeights ";
      r.print(up + "\n\n ");
      if (par_mode >= 0) r.printf("Parallel-Mode[%d] ", par_mode);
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

    if (par_mode == 0) {
      for (const std::string& f : files) trainer.add_acc_file(f);
    } else {
      LabelStore labels;
      labels.set_options(label_options_from(cfg));
      if (a.has('G')) labels.set_format(a.str('G'));
      for (const OptionValue* i : a.all('I')) labels.add_mlf(i->values[0]);
      if (a.has('L')) labels.set_label_dir(a.str('L'));
      if (a.has('X')) labels.set_label_ext(a.str('X'));
      const int skipped = trainer.accumulate(files, labels, cfg, r);
      if (skipped > 0)
        r.printf(" %d of %d utterances could not be aligned and were skipped\n", skipped,
                 static_cast<int>(files.size()));
    }
    const std::string out_dir = a.str_or('M', "");
    if (par_mode > 0) {
      trainer.save_accs(join_path(out_dir, strf("HER%d.acc", par_mode)));
      return 0;
    }
    if (a.has('s')) write_file_atomic(a.str('s'), trainer.format_stats(), 2311);
    trainer.update(r);
    if (r.tracing(1)) r.printf("Saving hmm's to dir %s\n", out_dir.empty() ? "Current" : out_dir.c_str());
    r.flush();
    save_hmm_set(hs, out_dir, a.str_or('o', ""), "", binary, mcfg);
    if (r.tracing(1)) {
      r.printf("Reestimation complete - average log prob per frame = %e\n",
               trainer.total_log_prob() / static_cast<double>(trainer.total_frames()));
      r.printf("     - total frames seen          = %e\n",
               static_cast<double>(trainer.total_frames()));
    }
    return 0;
  });
}
