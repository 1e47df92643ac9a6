// HLEd: edit label files with a script of commands, as HTK 3.4.1's HLEd.
#include <algorithm>
#include <cstdio>

#include "htkio/base/cmdline.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/labels/label.h"
#include "htkio/base/strings.h"
#include "htkio/dict/dict.h"
#include "transcription/editing/label_edit.h"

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

// HLEd -n: each label name once, in order of first output. HTK never
// lists "1".."99" (its level numbers are preset labels).
void record_new_label(const std::string& name, std::vector<std::string>& seen, std::string& out) {
  auto n = parse_long(name);
  if (n && *n >= 1 && *n <= 99 && std::to_string(*n) == name) return;
  if (std::find(seen.begin(), seen.end(), name) != seen.end()) return;
  seen.push_back(name);
  out += name + "\n";
}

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
    LabelStore store;
    LabelOptions lopt = LabelOptions::from_config(a.config());
    HLEdOptions eopt;
    std::optional<MlfWriter> mlf;
    std::string mlf_path, new_dir, new_ext = "lab", dict_file, new_labels_file;
    for (const auto& o : a.options()) {
      const std::string v = o.values.empty() ? "" : o.values[0];
      switch (o.letter) {
        case 'b': eopt.no_bounds = true; break;
        case 'd': dict_file = v; break;
        case 'g': {
          auto g = parse_double(v);
          if (v.find('.') == std::string::npos)  // HTK wants a float here
            raise(1219, "HLEd: Min fill gap expected (100ns units)");
          if (*g < 0.0 || *g > 100000000.0)
            raise(5022, "GetChkedFlt: Float arg out of range in g option");
          eopt.min_gap = *g;
          break;
        }
        case 'i': mlf_path = v; break;
        case 'l': new_dir = v; break;
        case 'm': lopt.strip_triphones = true; break;
        case 'n': new_labels_file = v; break;
        case 'G': lopt.source_format = label_format_from_string(v); break;
        case 'I': store.add_mlf(v); break;
        case 'P': lopt.target_format = label_format_from_string(v); break;
        case 'Q': rep.print(kCommands); return 0;
        case 'X': new_ext = v; break;
        default: break;
      }
    }
    store.set_options(lopt);
    const auto& pos = a.positional();
    if (pos.empty()) raise(1219, "HLEd: Edit script file name expected");
    HLEdScript script = parse_hled_script(read_file(pos[0], 1210, "ReadScript"), pos[0]);
    Dictionary dict;
    if (!dict_file.empty()) {
      try {
        dict = Dictionary::load(dict_file);
      } catch (HtkError& e) {
        throw e.wrap(1213, "HLEd: ReadDict failed");
      }
      eopt.dict = &dict;
    }
    if (!mlf_path.empty()) mlf.emplace(mlf_path, lopt);
    LabelEditor editor(script, eopt);
    std::string new_labels;
    std::vector<std::string> seen;
    auto edit_file = [&](const std::string& labfn) {
      if (rep.tracing(1)) rep.printf("Editing file: %s\n", labfn.c_str());
      Transcription out = editor.edit(store.load(labfn), rep);
      std::string dir = new_dir.empty() ? dir_of(labfn) : new_dir;
      std::string outfn = join_path(dir, strip_extension(base_name(labfn)));
      if (!new_ext.empty()) outfn += "." + new_ext;
      if (!new_labels_file.empty())
        for (const LabelList& ll : out.alternatives)
          for (const Label& l : ll.labels) record_new_label(l.name, seen, new_labels);
      try {
        if (mlf) mlf->add(outfn, out);
        else write_label_file(outfn, out, lopt);
      } catch (HtkError& e) {
        throw e.wrap(1214, "EditFile: Cannot save file " + outfn);
      }
      if (rep.tracing(1)) {
        const auto& c = editor.counts();
        rep.printf("   %d adds; %d deletes; %d replaces; %d changes; %d merges\n", c.adds,
                   c.deletes, c.replaces, c.changes, c.merges);
      }
    };
    for (size_t k = 1; k < pos.size(); ++k) {
      if (is_mlf_file(pos[k])) {
        size_t idx = store.num_mlfs();
        store.add_mlf(pos[k]);
        for (const std::string& p : store.entry_patterns(idx)) edit_file(p);
      } else {
        edit_file(pos[k]);
      }
    }
    rep.print(editor.find_totals());
    if (!new_labels_file.empty()) write_file_atomic(new_labels_file, new_labels, 1211);
    if (mlf) mlf->commit();
    return 0;
  });
}
