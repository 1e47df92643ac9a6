// HList: list the contents of HTK parameter and waveform files.
#include <climits>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm_vq.h"
#include "htkio/wave/waveform.h"
#include "tools/hlist.h"

using namespace ghtk;

namespace {

long checked(const OptionValue& o, long lo, long hi) {
  auto v = parse_long(o.values.at(0));
  if (!v) raise(5021, strf("GetChkedInt: Integer Arg Required for %c option", o.letter));
  if (*v < lo || *v > hi)
    raise(5022, strf("GetChkedInt: %ld out of range in option -%c [%ld..%ld]", *v, o.letter,
                     lo, hi));
  return *v;
}

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "HList";
  spec.synopsis = "HList [options] file ...";
  spec.unknown_switch_code = 1119;
  spec.options = {
      {'d', "", "", "Map observations to VQ symbols", "off"},
      {'e', "i", "N", "Stop after sample N", "0"},
      {'h', "", "", "List the source header", "off"},
      {'i', "i", "N", "Print N items per line", "10"},
      {'n', "i", "N", "Split data into N streams", "1"},
      {'o', "", "", "List the observation structure", "off"},
      {'p', "", "", "Play back audio input", "off"},
      {'r', "", "", "Print raw values only", "off"},
      {'s', "i", "N", "Begin at sample N", "0"},
      {'t', "", "", "List the target header", "off"},
      {'z', "", "", "Do not print the data", "on"},
      standard_option('F'),
  };
  spec.usage_notes =
      "\n Extended names \"logical=physical[s,e]\" list frames s..e of physical.\n"
      " SOURCEFORMAT = CSV lists a CSV capture (see HCopy's usage).\n";
  return run_tool(argc, argv, spec, [](Args& a, Reporter& rep) {
    // HParm attaches the codebook of a _V target when it starts.
    const VqCodebook codebook = load_tool_codebook(a.config(), 1100, "HList");
    ListOptions opt;
    opt.codebook = &codebook;
    opt.format = to_upper(a.config().string_or("HLIST", "SOURCEFORMAT", ""));
    // In command-line order: -e is checked against the -s seen before it.
    for (const auto& o : a.options()) {
      switch (o.letter) {
        case 'd': opt.force_discrete = true; break;
        case 'e': opt.end = checked(o, opt.start, LONG_MAX); break;
        case 'h': opt.source_header = true; break;
        case 'i': opt.items = static_cast<int>(checked(o, 1, 100)); break;
        case 'n': opt.streams = static_cast<int>(checked(o, 1, 4)); break;
        case 'o': opt.structure = true; break;
        case 'r': opt.raw = true; break;
        case 's': opt.start = checked(o, 0, LONG_MAX); break;
        case 't': opt.target_header = true; break;
        case 'z': opt.print_data = false; break;
        case 'F': opt.format = to_upper(o.values.at(0)); break;
        default: break;
      }
    }
    if (opt.format == "HTK") opt.format.clear();
    if (!opt.format.empty() && opt.format != "CSV" && !is_waveform_format(opt.format))
      raise(6270, "HList: cannot read " + opt.format + " data");
    if (a.positional().empty()) raise(1119, "HList: List file name expected");
    for (const auto& f : a.positional()) list_file(f, opt, a.config(), rep);
    return 0;
  });
}
