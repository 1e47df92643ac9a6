// HVite: Viterbi recognition with a word network, or forced alignment.
// This file holds the option table and the mapping of the arguments to
// HViteOptions, with HTK's range checks and consistency errors (3219,
// 3230, 5022); tools/hvite does the work.
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/hvite.h"
#include "tools/hvite_stream.h"

using namespace ghtk;

namespace {

ToolSpec hvite_tool_spec() {
  ToolSpec spec;
  spec.name = "HVite";
  spec.synopsis = "HVite [options] VocabFile HMMList DataFiles...";
  spec.unknown_switch_code = 3219;
  spec.options = {
      {'a', "", "", "align from label files", "off"},
      {'b', "s", "s", "def s as utterance boundary word", "none"},
      {'c', "f", "f", "tied mixture pruning (unused)", "10.0"},
      {'d', "s", "s", "dir to find hmm definitions", "current"},
      {'f', "", "", "output full state alignment", "off"},
      {'h', "s|ss", "s [s [s]]", "set speaker name pattern", "*.%%%"},
      {'i', "s", "s", "Output transcriptions to MLF s", "off"},
      {'j', "i", "i", "Online MLLR adaptation every i utts (not supported)", "off"},
      {'k', "", "", "use an input transform", "off"},
      {'l', "s", "s", "dir to store label files", "current"},
      {'m', "", "", "output model alignment", "off"},
      {'n', "i|f", "i [N]", "N-best recognition (using i tokens)", "off"},
      {'o', "s", "s", "output label formating NCSTWMX", "none"},
      {'p', "f", "f", "inter model trans penalty (log)", "0.0"},
      {'q', "s", "s", "output lattice formating ABtvaldmnr", "tvaldmn"},
      {'r', "f", "f", "pronunciation prob scale factor", "1.0"},
      {'s', "f", "f", "grammar scale factor", "1.0"},
      {'t', "f|ff", "f [f f]", "set pruning threshold", "0.0"},
      {'u', "i", "i", "set pruning max active", "0"},
      {'v', "f", "f", "set word end pruning threshold", "0.0"},
      {'w', "|s", "[s]", "recognise from network", "off"},
      {'x', "s", "s", "extension for hmm files", "none"},
      {'y', "s", "s", "output label file extension", "rec"},
      {'z', "s", "s", "generate lattices with extension s", "off"},
      thread_option(),
      {'R', "s", "s", "recognise a stream, format s", "off"},
      standard_option('F'),
      standard_option('G'),
      standard_option('H'),
      standard_option('I'),
      {'J', "s|s", "dir [ext]", "Set input transform dir", "none"},
      standard_option('L'),
      standard_option('P'),
      standard_option('X'),
  };
  spec.usage_notes =
      "\n -N and -R are GraspHTK additions. -N n (or the config variable\n"
      " NUMTHREADS) decodes files on n threads, with the same output as one\n"
      " thread, in the same order. -R recognises a live stream: frames are\n"
      " read from stdin (or a data file named after the HMM list) as HTK\n"
      " parameter data (htk) or text rows (text); each word is printed as \"start end word score\"\n"
      " as soon as every surviving token agrees on it, then \".\" at the end.\n"
      " -R cannot be combined with -n.\n"
      " -k applies each speaker's transform (HERest -u a's MLLRMEAN, or CMLLR with\n"
      " one transform for all classes) found in the -J directories; incremental\n"
      " adaptation (-j) is not supported.\n";
  return spec;
}

// -k -J -h as HTK's XFInfo; -J and -h must be followed by another option.
void xform_options(const Args& a, HViteOptions& o) {
  o.use_xform = a.has('k');
  for (const OptionValue* v : a.all('J')) {
    o.xform_dirs.push_back(v->values[0]);
    if (v->values.size() > 1) o.xform_ext = v->values[1];
  }
  if (const OptionValue* h = a.last('h'))  // the input mask: the second, else the first
    o.speaker_mask = h->values.size() > 1 ? h->values[1] : h->values[0];
  if (!a.options().empty()) {
    const char last = a.options().back().letter;
    if (last == 'J') raise(2319, "HVite: cannot have -J as the last option");
    if (last == 'h') raise(2319, "HERest: cannot have -h as the last option");
  }
}

HViteOptions hvite_options_from(const Args& a) {
  HViteOptions o;
  DecoderOptions& d = o.dec;
  o.align = a.has('a');
  if (a.has('b')) o.boundary = a.str('b');
  if (a.has('d')) o.hmm_dir = a.str('d');
  if (a.has('c')) a.checked_real('c', 0.0, 1000.0);
  d.states = a.has('f');
  d.models = a.has('m');
  if (a.has('i')) o.out_mlf = a.str('i');
  if (a.has('j')) raise(3230, "HVite: incremental adaptation (-j) is not supported");
  xform_options(a, o);
  o.threads = thread_count(a, 256);
  if (a.has('l')) o.lab_dir = a.str('l');
  if (a.has('n')) {
    o.n_toks = static_cast<int>(a.checked_int('n', 2, 1024));
    const OptionValue* n = a.last('n');
    if (n->values.size() >= 2) {
      const auto v = parse_long(n->values[1]);
      if (!v) raise(5021, "GetChkedInt: Integer Arg Required for n option");
      if (*v < 1 || *v > 10000)
        raise(5022, strf("GetChkedInt: %ld out of range in option -n [1..10000]", *v));
      o.n_trans = static_cast<int>(*v);
    }
    d.n_toks = o.n_toks;
  }
  if (a.has('o')) o.lab_form = a.str('o'), o.has_lab_form = true;
  if (a.has('q')) o.lat_fields = LatticeFields::from_letters(a.str('q'));
  if (a.has('z')) o.lat_ext = a.str('z');
  if (a.has('p')) d.word_pen = a.checked_real('p', -1000.0, 1000.0);
  if (a.has('r')) d.pr_scale = a.checked_real('r', 0.0, 1000.0);
  if (a.has('s')) d.lm_scale = a.checked_real('s', 0.0, 1000.0);
  if (a.has('t')) {
    d.gen_beam = a.checked_real('t', 0.0, 1.0e20);
    if (d.gen_beam == 0.0) d.gen_beam = 1.0e10;
    const OptionValue* t = a.last('t');
    o.beam_lim = d.gen_beam;
    if (t->values.size() >= 3) {
      o.beam_inc = parse_double(t->values[1]).value_or(0.0);
      o.beam_lim = parse_double(t->values[2]).value_or(0.0);
      if (o.beam_inc < 0 || o.beam_lim < 0)
        raise(5022, "GetChkedFlt: beam increment and limit must not be negative in option -t");
      if (o.beam_lim < d.gen_beam + o.beam_inc) o.beam_lim = d.gen_beam, o.beam_inc = 0.0;
    }
  }
  d.n_beam = d.gen_beam;  // HTK: the non-best tokens' beam is the first -t beam
  if (a.has('u')) d.max_active = static_cast<int>(a.checked_int('u', 0, 100000));
  if (a.has('v')) {
    d.word_beam = a.checked_real('v', 0.0, 1.0e20);
    if (d.word_beam == 0.0) d.word_beam = 1.0e10;
  }
  if (a.has('w')) {
    const OptionValue* w = a.last('w');
    if (w->values.empty() || w->values[0].empty())
      o.net_per_file = true;
    else
      o.net_file = w->values[0];
  }
  if (a.has('x')) o.hmm_ext = a.str('x');
  if (a.has('y')) o.lab_ext = a.str('y');
  for (const OptionValue* v : a.all('H')) o.mmfs.push_back(v->values.at(0));
  for (const OptionValue* v : a.all('I')) o.mlfs.push_back(v->values.at(0));
  if (a.has('L')) o.lab_in_dir = a.str('L');
  if (a.has('X')) o.lab_in_ext = a.str('X');
  if (a.has('G')) o.lab_in_format = a.str('G');
  if (a.has('P')) o.lab_out_format = a.str('P');
  o.force_out = a.config().bool_or("HREC", "FORCEOUT", false);
  const auto& pos = a.positional();
  if (pos.size() < 1) raise(3219, "HVite: Dictionary file name expected");
  if (pos.size() < 2) raise(3219, "HVite: HMM list  file name expected");
  o.dict_file = pos[0];
  o.hmm_list = pos[1];
  if (o.net_per_file && o.align)
    raise(3230, "HVite: Must choose either alignment from network or labels");
  return o;
}

std::vector<std::string> hvite_data_files(const Args& a) {
  const auto& pos = a.positional();
  if (pos.size() <= 2) {
    if (!a.has('w') || a.last('w')->values.empty())
      raise(3230, "HVite: Network must be specified for recognition from audio");
    raise(3230, "HVite: no data files (audio input is not supported)");
  }
  const bool network = a.has('w') && !a.last('w')->values.empty() && !a.last('w')->values[0].empty();
  for (size_t i = 2; i < pos.size(); ++i)
    if (a.positional_is_switch(i))
      raise(3219, network ? "DoRecognition: Data file name expected"
                          : "DoAlignment: Data file name expected");
  return {pos.begin() + 2, pos.end()};
}

}  // namespace

int main(int argc, char** argv) {
  return run_tool(argc, argv, hvite_tool_spec(), [](Args& a, Reporter& rep) {
    if (a.has('F')) a.config().set("HPARM", "SOURCEFORMAT", a.str('F'));  // HTK's -F
    HViteOptions opt = hvite_options_from(a);
    if (opt.n_toks > 1 && opt.lat_ext.empty() && opt.n_trans == 1)
      rep.warning(3230, "HVite: Performing nbest recognition with no nbest output");
    if (opt.n_toks > 1 && !opt.lat_ext.empty() && opt.n_trans > 1)
      rep.warning(3230, "HVite: Performing nbest recognition with 1-best and lattices output");
    if (opt.n_toks <= 1 && !opt.lat_ext.empty())
      rep.warning(3230, "HVite: lattices (-z) need several tokens (-n i, i > 1); none written");
    HVite hv(opt, a.config(), rep);
    if (a.has('R')) {
      const auto& pos = a.positional();
      recognise_stream(hv, stream_format_from_string(a.str('R')), pos.size() > 2 ? pos[2] : "-",
                       a.config());
      return 0;
    }
    hv.run(hvite_data_files(a));
    return 0;
  });
}
