#include "tools/hled.h"

#include <algorithm>
#include <optional>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/dict/dict.h"
#include "transcription/editing/edit_script.h"

namespace ghtk {
namespace {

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

void run_hled(const HLEdJob& job, Reporter& rep) {
  LabelStore store;
  for (const std::string& m : job.mlfs) store.add_mlf(m);
  store.set_options(job.labels);
  EditScript script =
      parse_edit_script(read_source_file(job.script_file, 1210, "ReadScript: Can't open file"), job.script_file);
  LabelEditOptions eopt = job.edit;
  Dictionary dict;
  if (!job.dict_file.empty()) {
    dict = with_frame(1213, "HLEd: ReadDict failed", [&] { return Dictionary::load(job.dict_file); });
    eopt.dict = &dict;
  }
  std::optional<MlfWriter> mlf;
  if (!job.out_mlf.empty()) mlf.emplace(job.out_mlf, job.labels);
  LabelEditor editor(script, eopt);
  std::string new_labels;
  std::vector<std::string> seen;
  auto edit_file = [&](const std::string& labfn) {
    if (rep.tracing(1)) rep.printf("Editing file: %s\n", labfn.c_str());
    Transcription out = editor.edit(store.load(labfn), rep);
    std::string dir = job.out_dir.empty() ? dir_of(labfn) : job.out_dir;
    std::string outfn = join_path(dir, strip_extension(base_name(labfn)));
    if (!job.out_ext.empty()) outfn += "." + job.out_ext;
    if (!job.new_labels_file.empty())
      for (const LabelList& ll : out.alternatives)
        for (const Label& l : ll.labels) record_new_label(l.name, seen, new_labels);
    try {
      if (mlf) mlf->add(outfn, out);
      else write_label_file(outfn, out, job.labels);
    } catch (HtkError& e) {
      throw e.wrap(1214, "EditFile: Cannot save file " + outfn);
    }
    if (rep.tracing(1)) {
      const auto& c = editor.counts();
      rep.printf("   %d adds; %d deletes; %d replaces; %d changes; %d merges\n", c.adds,
                 c.deletes, c.replaces, c.changes, c.merges);
    }
  };
  for (const std::string& f : job.label_files) {
    if (is_mlf_file(f)) {
      size_t idx = store.num_mlfs();
      store.add_mlf(f);
      for (const std::string& p : store.entry_patterns(idx)) edit_file(p);
    } else {
      edit_file(f);
    }
  }
  rep.print(editor.find_totals());
  if (!job.new_labels_file.empty()) write_file_atomic(job.new_labels_file, new_labels, 1211);
  if (mlf) with_frame(1214, "HCopy: Cannot write to MLF", [&] { mlf->commit(); });
}

}  // namespace ghtk
