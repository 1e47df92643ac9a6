// HCopy: copy, convert, cut and join HTK parameter files; import CSV
// glove captures into USER files.
#include <malloc.h>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/wave/waveform.h"
#include "tools/hcopy.h"

using namespace ghtk;

namespace {

constexpr double kMaxTime = 1e13;  // HCopy's limit on -s/-e/-m (1e6 s)

double checked_time(const OptionValue& o, double lo) {
  auto v = parse_double(o.values.at(0));
  if (!v) raise(5021, strf("GetChkedFlt: Float Arg Required for %c option", o.letter));
  if (*v < lo || *v > kMaxTime)
    raise(5022, strf("GetChkedFlt: %g out of range in option -%c", *v, o.letter));
  return *v;
}

long int_value(const OptionValue& o, size_t i, long lo, long hi) {
  auto v = parse_long(o.values.at(i));
  if (!v || *v < lo || *v > hi)
    raise(5022, strf("GetChkedInt: %s out of range in option -%c [%ld..%ld]",
                     o.values.at(i).c_str(), o.letter, lo, hi));
  return *v;
}

}  // namespace

int main(int argc, char** argv) {
  // A file's buffers (a waveform is ~100 kB a second) are taken again from
  // the heap for the next file instead of being mapped, faulted in and
  // unmapped each time: a third of HCopy's time otherwise.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  ToolSpec spec;
  spec.name = "HCopy";
  spec.synopsis = "HCopy [options] src [ + src ...] tgt ...";
  spec.unknown_switch_code = 1019;
  spec.options = {
      {'a', "i", "i", "Take segments from level i labels", "1"},
      {'e', "f", "t", "Stop copying at time t", "EOF"},
      {'i', "s", "mlf", "Write output labels to MLF mlf", "null"},
      {'l', "s", "dir", "Write output label files to dir", "current"},
      {'m', "f", "t", "Widen label segments by t", "0"},
      {'n', "i|i", "i [j]", "Copy the i'th [to j'th] label", "off"},
      {'s', "f", "t", "Begin copying at time t", "0"},
      {'t', "i", "n", "Wrap trace lines after n chars", "70"},
      {'x', "s|i", "s [n]", "Copy [the n'th] label named s", "off"},
      standard_option('F'), standard_option('G'), standard_option('I'),
      standard_option('L'), standard_option('O'), standard_option('P'),
      standard_option('X'), thread_option(),
  };
  spec.usage_notes =
      "\n Times are in 100ns units. Groups are \"src [+ src ...] tgt\"; -S gives them too.\n"
      " Config: TARGETKIND (e.g. USER_D_A), SAVECOMPRESSED, SAVEWITHCRC (default T),\n"
      " NATURALWRITEORDER, DELTAWINDOW, ACCWINDOW, THIRDWINDOW, SIMPLEDIFFS.\n"
      " CSV import: SOURCEFORMAT = CSV reads one frame per text line (fields split\n"
      " by , ; tab or spaces) into a USER file. CSVCOLUMNS picks 0-based columns:\n"
      " \"0-15 16-31 max(16-31)\" = 33 features (max() = largest of those columns);\n"
      " unset = all. CSVHEADER = T/F skips/keeps line 1 (default: skipped when not\n"
      " numeric). SOURCERATE = sample period in 100ns (default 100000 = 100 Hz).\n"
      " Waveforms: SOURCEFORMAT = WAV, NIST, TIMIT, NOHEAD, ALIEN (HEADERSIZE), FLAC, AIFF,\n"
      " OGG or SNDFILE, coded to TARGETKIND (e.g. MFCC_0_D_A) with TARGETRATE, WINDOWSIZE,\n"
      " NUMCHANS, NUMCEPS, PREEMCOEF, ... as HTK; -N n (or NUMTHREADS) codes n file groups\n at a time.\n";
  return run_tool(argc, argv, spec, [](Args& a, Reporter& rep) {
    CopyOptions opt;
    const int threads = thread_count(a, 256);
    opt.trace = static_cast<int>(a.config().int_or("HCOPY", "TRACE", 0));
    if (a.trace()) opt.trace = a.trace();
    opt.source_format = to_upper(a.config().string_or("HCOPY", "SOURCEFORMAT", ""));
    std::string target_format = to_upper(a.config().string_or("HCOPY", "TARGETFORMAT", "HTK"));
    for (const auto& o : a.options()) {
      switch (o.letter) {
        case 'a': opt.aux = static_cast<int>(int_value(o, 0, 1, 100000)) - 1; break;
        case 'e': opt.end = checked_time(o, -kMaxTime); opt.times_set = opt.chop = true; break;
        case 'i': opt.out_mlf = o.values[0]; opt.labels = true; break;
        case 'l': opt.out_label_dir = o.values[0]; opt.labels = true; break;
        case 'm': opt.margin = checked_time(o, -kMaxTime); opt.chop = true; break;
        case 'n':
          opt.label_start = static_cast<int>(int_value(o, 0, -100000, 100000));
          if (o.values.size() > 1) opt.label_end = static_cast<int>(int_value(o, 1, -100000, 100000));
          opt.chop = true;
          break;
        case 's': opt.start = checked_time(o, 0); opt.times_set = opt.chop = true; break;
        case 't': opt.trace_width = static_cast<int>(int_value(o, 0, 10, 100000)); break;
        case 'x':
          opt.label_name = o.values[0];
          if (o.values.size() > 1) opt.label_rep = static_cast<int>(int_value(o, 1, 1, 100000));
          opt.chop = opt.labels = true;
          break;
        case 'F': opt.source_format = to_upper(o.values[0]); break;
        case 'G': opt.label_format = o.values[0]; opt.labels = true; break;
        case 'I': opt.mlfs.push_back(o.values[0]); opt.labels = true; break;
        case 'L': opt.label_dir = o.values[0]; opt.labels = true; break;
        case 'O': target_format = to_upper(o.values[0]); break;
        case 'P': opt.out_label_format = o.values[0]; opt.labels = true; break;
        case 'X': opt.label_ext = o.values[0]; opt.labels = true; break;
        default: break;
      }
    }
    if (opt.source_format == "HTK") opt.source_format.clear();
    if (!opt.source_format.empty() && opt.source_format != "CSV" &&
        !is_waveform_format(opt.source_format))
      raise(6270, "HCopy: cannot read " + opt.source_format + " data");
    if (target_format != "HTK")
      raise(6270, "SaveBuffer: Cannot save data as " + target_format + " (HTK only)");
    const auto& words = a.positional();
    if (words.size() == 1) raise(1019, "HCopy: Target file or + operator expected");
    Copier copier(opt, a.config(), rep);
    // The groups before a malformed one are copied first, as HTK does.
    std::vector<CopyGroup> groups;
    std::exception_ptr bad_args;
    size_t i = 0;
    try {
      while (words.size() - i > 1) {
        CopyGroup g;
        g.sources.push_back(words[i++]);
        g.target = words[i++];
        while (g.target == "+") {
          if (i >= words.size()) raise(1019, "HCopy: Append file name expected");
          g.sources.push_back(words[i++]);
          if (i >= words.size()) raise(1019, "HCopy: Target file or + operator expected");
          g.target = words[i++];
        }
        groups.push_back(std::move(g));
      }
    } catch (const HtkError&) {
      bad_args = std::current_exception();
    }
    copier.copy(std::move(groups), threads);
    if (bad_args) std::rethrow_exception(bad_args);
    copier.finish();
    if (i < words.size()) rep.warning(1019, "HCopy: Unused args ignored");
    return 0;
  });
}
