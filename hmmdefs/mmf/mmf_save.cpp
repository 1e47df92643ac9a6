// Saving HMM sets (HTK SaveHMMSet, SaveInOneFile, FixOrphanMacros): which
// file each macro and model goes to, and the output file names.
#include <algorithm>
#include <utility>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// HTK MakeFN: base name of fn in dir (default: fn's own) with ext (default:
// fn's own).
std::string make_fn(const std::string& fn, const std::string& dir, const std::string& ext) {
  std::string name = base_name(fn);
  std::string path = dir.empty() ? dir_of(fn) : dir;
  std::string e = ext.empty() ? extension_of(name) : ext;
  std::string out = path;
  if (!out.empty() && out.back() != '/') out += '/';
  out += strip_extension(name);
  if (!e.empty()) out += "." + e;
  return out;
}

// Macros and models not yet in any file get one, by HTK's heuristic: the
// first file holding models (states, mixtures a file earlier if possible).
void fix_orphan_macros(HmmSet& hs, const MmfConfig& cfg) {
  int nfiles = static_cast<int>(hs.mmfs.size());
  int num_macs = hs.num_deleted_orphans(), num_hmms = 0;
  int firsth = nfiles + 1, firsts = nfiles + 1, firstm = nfiles + 1, firstx = nfiles + 1;
  std::vector<MacroEntry*> order = hs.table_order();
  for (MacroEntry* m : order) {
    if (m->fidx == 0) {
      if (m->type == 'h') ++num_hmms;
      else if (m->type != 'l' && m->type != 'o') ++num_macs;
    } else if (m->type == 'h') {
      firsth = std::min(firsth, m->fidx);
    } else if (m->type == 's') {
      firsts = std::min(firsts, m->fidx);
    } else if (m->type == 'm') {
      firstm = std::min(firstm, m->fidx);
    }
  }
  if (!((num_hmms > 1 && !cfg.keep_distinct) || num_macs > 0)) return;
  if (hs.mmfs.empty()) {
    hs.mmfs.push_back({cfg.orphan_mac_file, true});
    nfiles = 1;
  }
  if (firsth > nfiles) firsth = nfiles;
  if (firsts > firsth) {
    firsts = firsth;
    if (firsts > 2) --firsts;
  }
  if (firstm > firsts) firstm = firsts;
  if (firstx > firstm) firstx = firstm;
  for (MacroEntry* m : order) {
    if (m->fidx != 0) continue;
    switch (m->type) {
      case 'l': break;
      case 'h': if (!cfg.keep_distinct) m->fidx = firsth; break;
      case 's': m->fidx = firsts; break;
      case 'm': m->fidx = firstm; break;
      default: m->fidx = firstx; break;
    }
  }
}

}  // namespace

void save_in_one_file(HmmSet& hs, const std::string& path) {
  for (MmfFile& f : hs.mmfs) f.loaded = false;
  int idx = add_mmf(hs, path);
  hs.mmfs[idx - 1].loaded = true;
  // HTK gives every entry the number of files, which is the new file's
  // index unless the path was already listed.
  int fidx = static_cast<int>(hs.mmfs.size());
  for (MacroEntry* m : hs.table_order())
    if (m->type != 'l') m->fidx = fidx;
  for (const InputXFormPtr& x : hs.input_xform_macros) x->fidx = fidx;
}

void save_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                  const std::string& macro_ext, bool binary, const MmfConfig& cfg) {
  fix_orphan_macros(hs, cfg);
  binary = binary || cfg.save_binary;
  // Everything is formatted before anything is written, so a set that
  // cannot be written leaves no file behind.
  struct Output {
    std::string path, data;
    const char* failure;
  };
  std::vector<Output> outputs;
  for (size_t i = 0; i < hs.mmfs.size(); ++i)
    if (hs.mmfs[i].loaded)
      outputs.push_back({make_fn(hs.mmfs[i].path, hmm_dir, macro_ext),
                         format_mmf(hs, static_cast<int>(i) + 1, binary, cfg),
                         "SaveHMMSet: Cannot create MMF file"});
  for (const MacroEntry* m : hs.table_order())
    if (m->type == 'h' && m->fidx == 0)
      outputs.push_back({make_fn(m->name, hmm_dir, hmm_ext), format_hmm_file(hs, *m->hmm, binary, cfg),
                         "SaveHMMSet: Cannot create HMM file"});
  for (const Output& o : outputs) write_file_atomic(o.path, o.data, 7011, o.failure);
}

}  // namespace ghtk
