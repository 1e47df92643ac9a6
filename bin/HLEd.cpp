// HLEd: edit label files with a script of commands, as HTK 3.4.1's HLEd.
#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "tools/hled.h"

using namespace ghtk;

namespace {

const char* kCommands =
    "\nHLEd commands (one a line, labels to the end of the line):\n"
    " CH X A Y B  relabel Y as X where its neighbours are in contexts A and B\n"
    " DC A B ...  define context A as the labels B ...\n"
    " DE A ...    delete labels A ...\n"
    " DL [N]      delete the current level (or level N)\n"
    " EX          expand A_B_C labels (or words, with -d) into parts\n"
    " FG X        fill gaps longer than -g with X\n"
    " FI A Y B    count Y in contexts A and B\n"
    " IS A B      insert A at the start and B at the end\n"
    " IT          toggle ignoring triphone contexts when matching\n"
    " LC [X]      make left-context labels (X at the start)\n"
    " ME X A ...  merge each run A ... into X\n"
    " ML N        move to level N\n"
    " NB X        X is not an inter-word boundary\n"
    " RC [X]      make right-context labels (X at the end)\n"
    " RE X A ...  replace labels A ... by X\n"
    " SB X        X marks sentence boundaries for contexts\n"
    " SO          sort labels by time\n"
    " SP          write each level as a separate alternative\n"
    " TC [X [Y]]  make triphone labels (X at the start, Y at the end)\n"
    " WB X        X is an inter-word boundary\n";

}  // namespace

int main(int argc, char** argv) {
  ToolSpec spec;
  spec.name = "HLEd";
  spec.synopsis = "HLEd [options] edCmdFile labFiles...";
  spec.unknown_switch_code = 1219;
  spec.options = {
      {'b', "", "", "Suppress boundary times", "off"},
      {'d', "s", "s", "Load dictionary from s", "off"},
      {'i', "s", "s", "Output transcriptions to MLF s", "off"},
      {'g', "f", "f", "Set min gap for FG command to f", "50000.0"},
      {'l', "s", "s", "Dir to store output label file(s)", "current"},
      {'m', "", "", "Strip to monophones on loading", "off"},
      {'n', "s", "f", "Output list of all new labs to f", "off"},
      standard_option('G'),
      standard_option('I'),
      standard_option('P'),
      standard_option('Q'),
      {'X', "s", "ext", "Set output label file ext", "lab"},
  };
  spec.usage_notes = kCommands;
  return run_tool(argc, argv, spec, [](Args& a, Reporter& rep) {
    HLEdJob job;
    LabelOptions& lopt = job.labels;
    lopt = LabelOptions::from_config(a.config());
    for (const auto& o : a.options()) {
      const std::string v = o.values.empty() ? "" : o.values[0];
      switch (o.letter) {
        case 'b': job.edit.no_bounds = true; break;
        case 'd': job.dict_file = v; break;
        case 'g': {
          auto g = parse_double(v);
          if (v.find('.') == std::string::npos)  // HTK wants a float here
            raise(1219, "HLEd: Min fill gap expected (100ns units)");
          if (*g < 0.0 || *g > 100000000.0)
            raise(5022, "GetChkedFlt: Float arg out of range in g option");
          job.edit.min_gap = *g;
          break;
        }
        case 'i': job.out_mlf = v; break;
        case 'l': job.out_dir = v; break;
        case 'm': lopt.strip_triphones = true; break;
        case 'n': job.new_labels_file = v; break;
        case 'G': lopt.source_format = label_format_from_string(v); break;
        case 'I': job.mlfs.push_back(v); break;
        case 'P': lopt.target_format = label_format_from_string(v); break;
        case 'Q': rep.print(kCommands); return 0;
        case 'X': job.out_ext = v; break;
        default: break;
      }
    }
    const auto& pos = a.positional();
    if (pos.empty()) raise(1219, "HLEd: Edit script file name expected");
    job.script_file = pos[0];
    job.label_files.assign(pos.begin() + 1, pos.end());
    run_hled(job, rep);
    return 0;
  });
}
