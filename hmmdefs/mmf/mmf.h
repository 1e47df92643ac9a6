// Loading and saving HMM sets in HTK's HMM definition language (text and
// binary MMFs, single-model files), following HTK's HModel sequence:
//   HmmSet hs;  add -H files to hs.mmfs (add_mmf);
//   make_hmm_set(hs, list) or make_one_hmm(hs, name);
//   load_hmm_set(hs, dir, ext, cfg, rep);
//   ... train ...;  save_hmm_set(hs, out_dir, ext, "", binary, cfg);
// Errors are HtkError with HModel's numbers (7010 cannot open, 7050 syntax,
// naming file, line and token; 7030/7031/7032/7035/7036 for model errors).
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Config;
class Reporter;

// The HMODEL and HSHELL configuration variables that change how models are
// read and written.
struct MmfConfig {
  bool check = true;             // HMODEL: CHKHMMDEFS
  bool save_binary = false;      // HMODEL: SAVEBINARY
  bool keep_distinct = false;    // HMODEL: KEEPDISTINCT
  bool save_glob_opts = true;    // HMODEL: SAVEGLOBOPTS (~o in single-model files)
  bool allow_others = true;      // HMODEL: ALLOWOTHERHMMS
  std::string orphan_mac_file = "newMacros";  // HMODEL: ORPHANMACFILE
  bool natural_read_order = false;   // NATURALREADORDER (binary MMFs)
  bool natural_write_order = false;  // NATURALWRITEORDER
  bool save_input_xform = true;      // HMODEL: SAVEINPUTXFORM
  static MmfConfig from_config(const Config& cfg);
};

// Adds an MMF to be loaded (-H); a file already listed is not added twice.
// Returns its fidx (1-based).
int add_mmf(HmmSet& hs, const std::string& path);
// HTK MakeHMMSet: creates the logical/physical models of an HMM list
// (see hmmlist.h), not yet loaded.
void make_hmm_set(HmmSet& hs, const std::string& list_path);
// HTK MakeOneHMM: a set of one model named `name`.
void make_one_hmm(HmmSet& hs, const std::string& name);
// HTK LoadHMMSet: loads every -H file, then each model still undefined
// from hmm_dir/NAME[.hmm_ext]; checks the set, fixes missing gConsts,
// sets indexes. Options must be complete before any shared macro (7032).
void load_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                  const MmfConfig& cfg, Reporter* rep = nullptr);

// HTK CheckHSet: every state present, stream mixture weights summing to 1,
// Gaussian sizes matching the stream widths, variances positive; fixes
// missing gConsts. HtkError 7030/7031 naming the model, state, stream and
// mixture.
void check_hmm_set(HmmSet& hs);

// Conveniences for tools.
// -H files + HMM list (as HERest/HVite/HHEd).
HmmSet load_hmm_set(const std::vector<std::string>& mmf_files, const std::string& hmm_list,
                    const MmfConfig& cfg, Reporter* rep = nullptr);
// -H files + one model file such as proto/lr9 (as HCompV/HInit/HRest):
// model named by the file's base name without extension, loaded from its
// directory with its extension.
HmmSet load_single_hmm(const std::vector<std::string>& mmf_files, const std::string& hmm_file,
                       const MmfConfig& cfg, Reporter* rep = nullptr);

// HTK SaveInOneFile: everything goes to `path` on the next save (-w).
void save_in_one_file(HmmSet& hs, const std::string& path);
// HTK SaveHMMSet: each loaded MMF is rewritten as hmm_dir/BASE[.macro_ext]
// (hmm_dir "" = where it came from), each model not in an MMF as
// hmm_dir/NAME[.hmm_ext]. Orphan macros are homed first as HTK does.
// Files are written atomically.
void save_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                  const std::string& macro_ext, bool binary, const MmfConfig& cfg);

// The bytes HTK writes for MMF fidx (~o then macros then models).
std::string format_mmf(const HmmSet& hs, int fidx, bool binary, const MmfConfig& cfg);
// The bytes of a single-model file (optional ~o, then ~h and the model).
std::string format_hmm_file(const HmmSet& hs, const HmmDef& hmm, bool binary,
                            const MmfConfig& cfg);

}  // namespace ghtk
