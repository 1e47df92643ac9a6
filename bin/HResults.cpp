// HResults: recognition statistics of recognised label files against
// reference transcriptions, as HTK 3.4.1's HResults.
#include <climits>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/hresults.h"

using namespace ghtk;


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
    HResultsJob job;
    ScoringOptions& o = job.scoring;
    o.ref_level = static_cast<int>(cfg.int_or("HRESULTS", "REFLEVEL", 0));
    o.test_level = static_cast<int>(cfg.int_or("HRESULTS", "TESTLEVEL", 0));
    o.ignore_case = cfg.bool_or("HRESULTS", "IGNORECASE", false);
    o.nist_format = o.nist_align = cfg.bool_or("HRESULTS", "NISTSCORE", false);
    o.phrase_label = cfg.string_or("HRESULTS", "PHRASELABEL", o.phrase_label);
    o.unit_label = cfg.string_or("HRESULTS", "PHONELABEL", o.unit_label);
    if (auto m = cfg.get_string("HRESULTS", "SPEAKERMASK")) o.speaker_mask = *m;
    o.max_word_len = static_cast<int>(cfg.int_or("HRESULTS", "MAXWORDLEN", o.max_word_len));
    LabelOptions& lopt = job.labels;
    lopt = LabelOptions::from_config(cfg);
    lopt.strip_triphones = lopt.strip_triphones || cfg.bool_or("HRESULTS", "STRIPCONTEXT", false);
    job.ref_format = job.test_format = lopt.source_format;
    bool test_fmt_set = false;
    for (const auto& opt : a.options()) {
      const auto& v = opt.values;
      switch (opt.letter) {
        case 'a': o.phrase_label = v[0]; break;
        case 'b': o.unit_label = v[0]; break;
        case 'c': o.ignore_case = true; break;
        case 'd': o.max_depth = static_cast<int>(htk_checked_int(opt, 1, INT_MAX)); break;
        case 'e': o.equivalences.emplace_back(v[0], v[1]); break;
        case 'f': o.full = true; break;
        case 'g':
          job.test_format = label_format_from_string(v[0]);
          test_fmt_set = true;
          break;
        case 'h': o.nist_format = true; break;
        case 'j':
        case 'm': job.file_limit = htk_checked_int(opt, 1, INT_MAX); break;
        case 'k':
          if (v[0].find('%') == std::string::npos)
            raise(3319, "HResults: Speaker mask missing speaker");
          o.speaker_mask = v[0];
          break;
        case 'n': o.nist_align = true; break;
        case 'p': o.phone_stats = true; break;
        case 's': lopt.strip_triphones = true; break;
        case 't': o.aligned = true; break;
        case 'u': o.fa_time_unit = htk_checked_flt(opt, 0.001, 100.0); break;
        case 'w': o.word_spot = true; break;
        case 'z': o.null_name = v[0]; break;
        case 'G':
          job.ref_format = label_format_from_string(v[0]);
          if (!test_fmt_set) job.test_format = job.ref_format;
          break;
        case 'I': job.mlfs.push_back(v[0]); break;
        case 'L': job.label_dir = v[0]; break;
        case 'X': job.label_ext = v[0]; break;
        default: break;
      }
    }
    if (o.word_spot && (o.phone_stats || o.nist_align || o.nist_format || o.aligned ||
                        o.speaker_mask))
      rep.warning(3319, "HResults: Trying to use rec options in word spotting mode");
    const auto& pos = a.positional();
    if (pos.empty()) raise(3319, "HResults: Label Id List File expected");
    job.label_list = pos[0];
    job.rec_files.assign(pos.begin() + 1, pos.end());
    run_hresults(job, rep);
    return 0;
  });
}
