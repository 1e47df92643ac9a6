// HResults: recognition statistics of recognised label files against
// reference transcriptions, as HTK 3.4.1's HResults.
#include <climits>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/labels/label.h"
#include "htkio/base/strings.h"
#include "transcription/scoring/scorer.h"

using namespace ghtk;

namespace {

// HTK's GetChkedInt / GetChkedFlt checks, with their messages.
long checked_int(const OptionValue& o, long lo, long hi) {
  long v = *parse_long(o.values.at(0));  // the parser checked it is an integer
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedInt: Integer arg out of range in %c option", o.letter));
  return v;
}

double checked_flt(const OptionValue& o, double lo, double hi) {
  double v = *parse_double(o.values.at(0));
  if (v < lo || v > hi)
    raise(5022, strf("GetChkedFlt: Float arg out of range in %c option", o.letter));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "HResults";
  spec.synopsis = "HResults [options] labelList recFiles...";
  spec.unknown_switch_code = 3319;
  spec.options = {
      {'a', "s", "s", "Redefine string level label", "SENT"},
      {'b', "s", "s", "Redefine unitlevel label", "WORD"},
      {'c', "", "", "Ignore case differences", "off"},
      {'d', "i", "N", "Find best of N levels", "1"},
      {'e', "ss", "s t", "Label t is equivalent to s", ""},
      {'f', "", "", "Enable full results", "off"},
      {'g', "s", "fmt", "Set test label format to fmt", "HTK"},
      {'h', "", "", "Enable NIST style formatting", "off"},
      {'j', "i", "N", "Process only the first N rec files", "all"},
      {'k', "s", "s", "Results per spkr using mask s", "off"},
      {'m', "i", "N", "Process only the first N rec files", "all"},
      {'n', "", "", "Use NIST alignment procedure", "off"},
      {'p', "", "", "Output phoneme statistics", "off"},
      {'s', "", "", "Strip triphone contexts", "off"},
      {'t', "", "", "Output time aligned transcriptions", "off"},
      {'u', "f", "f", "False alarm time units (hours)", "1.0"},
      {'w', "", "", "Enable word spotting analysis", "off"},
      {'z', "s", "s", "Redefine null class name to s", "???"},
      standard_option('G'),
      standard_option('I'),
      standard_option('L'),
      standard_option('X'),
  };
  return run_tool(argc, argv, spec, [](Args& a, Reporter& rep) {
    const Config& cfg = a.config();
    HResultsOptions o;
    o.ref_level = static_cast<int>(cfg.int_or("HRESULTS", "REFLEVEL", 0));
    o.test_level = static_cast<int>(cfg.int_or("HRESULTS", "TESTLEVEL", 0));
    o.ignore_case = cfg.bool_or("HRESULTS", "IGNORECASE", false);
    o.nist_format = o.nist_align = cfg.bool_or("HRESULTS", "NISTSCORE", false);
    o.phrase_label = cfg.string_or("HRESULTS", "PHRASELABEL", o.phrase_label);
    o.unit_label = cfg.string_or("HRESULTS", "PHONELABEL", o.unit_label);
    if (auto m = cfg.get_string("HRESULTS", "SPEAKERMASK")) o.speaker_mask = *m;
    o.max_word_len = static_cast<int>(cfg.int_or("HRESULTS", "MAXWORDLEN", o.max_word_len));
    LabelStore store;
    LabelOptions lopt = LabelOptions::from_config(cfg);
    lopt.strip_triphones = lopt.strip_triphones || cfg.bool_or("HRESULTS", "STRIPCONTEXT", false);
    LabelFormat ref_fmt = lopt.source_format, test_fmt = lopt.source_format;
    bool test_fmt_set = false;
    long file_limit = INT_MAX;
    std::string ref_id, lab_dir;
    for (const auto& opt : a.options()) {
      const auto& v = opt.values;
      switch (opt.letter) {
        case 'a': o.phrase_label = v[0]; break;
        case 'b': o.unit_label = v[0]; break;
        case 'c': o.ignore_case = true; break;
        case 'd': o.max_depth = static_cast<int>(checked_int(opt, 1, INT_MAX)); break;
        case 'e': o.equivalences.emplace_back(v[0], v[1]); break;
        case 'f': o.full = true; break;
        case 'g':
          test_fmt = label_format_from_string(v[0]);
          test_fmt_set = true;
          break;
        case 'h': o.nist_format = true; break;
        case 'j':
        case 'm': file_limit = checked_int(opt, 1, INT_MAX); break;
        case 'k':
          if (v[0].find('%') == std::string::npos)
            raise(3319, "HResults: Speaker mask missing speaker");
          o.speaker_mask = v[0];
          break;
        case 'n': o.nist_align = true; break;
        case 'p': o.phone_stats = true; break;
        case 's': lopt.strip_triphones = true; break;
        case 't': o.aligned = true; break;
        case 'u': o.fa_time_unit = checked_flt(opt, 0.001, 100.0); break;
        case 'w': o.word_spot = true; break;
        case 'z': o.null_name = v[0]; break;
        case 'G':
          ref_fmt = label_format_from_string(v[0]);
          if (!test_fmt_set) test_fmt = ref_fmt;
          break;
        case 'I':
          store.add_mlf(v[0]);
          ref_id = v[0];
          break;
        case 'L':
          lab_dir = v[0];
          store.set_label_dir(v[0]);
          break;
        case 'X': store.set_label_ext(v[0]); break;
        default: break;
      }
    }
    store.set_options(lopt);
    if (o.word_spot && (o.phone_stats || o.nist_align || o.nist_format || o.aligned ||
                        o.speaker_mask))
      rep.warning(3319, "HResults: Trying to use rec options in word spotting mode");
    const auto& pos = a.positional();
    if (pos.empty()) raise(3319, "HResults: Label Id List File expected");
    ResultsScorer scorer(o, read_label_list(pos[0]), rep);
    scorer.set_ref_id(ref_id.empty() ? lab_dir : ref_id);
    long count = 0;
    auto match = [&](const std::string& rec) {
      std::string lab = store.label_name_for(rec);
      Transcription hyp = store.load(rec, test_fmt);
      scorer.match(rec, lab, hyp, store.load(lab, ref_fmt));
      ++count;
    };
    for (size_t k = 1; k < pos.size() && count < file_limit; ++k) {
      if (pos[k].size() > 1 && pos[k][0] == '-' && !parse_double(pos[k]))
        raise(3319, "HResults: recognition output file name expected");
      scorer.add_rec_id(pos[k]);
      if (is_mlf_file(pos[k])) {
        size_t idx = store.num_mlfs();
        store.add_mlf(pos[k]);
        for (const std::string& p : store.entry_patterns(idx)) {
          match(p);
          if (count >= file_limit) break;
        }
      } else {
        match(pos[k]);
      }
    }
    scorer.finish(static_cast<int>(count), count >= file_limit);
    return 0;
  });
}
