// Loading HMM sets: the HModel sequence (AddMMF, MakeHMMSet/MakeOneHMM,
// LoadHMMSet) over the parser in mmf_parser.cpp.
#include <set>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/mmf/mmf_parser.h"
#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

MmfConfig MmfConfig::from_config(const Config& cfg) {
  MmfConfig c;
  c.check = cfg.bool_or("HMODEL", "CHKHMMDEFS", c.check);
  c.save_binary = cfg.bool_or("HMODEL", "SAVEBINARY", c.save_binary);
  c.keep_distinct = cfg.bool_or("HMODEL", "KEEPDISTINCT", c.keep_distinct);
  c.save_glob_opts = cfg.bool_or("HMODEL", "SAVEGLOBOPTS", c.save_glob_opts);
  c.allow_others = cfg.bool_or("HMODEL", "ALLOWOTHERHMMS", c.allow_others);
  c.orphan_mac_file = cfg.string_or("HMODEL", "ORPHANMACFILE", c.orphan_mac_file);
  c.natural_read_order = cfg.bool_or("HSHELL", "NATURALREADORDER", c.natural_read_order);
  c.natural_write_order = cfg.bool_or("HSHELL", "NATURALWRITEORDER", c.natural_write_order);
  c.save_input_xform = cfg.bool_or("HMODEL", "SAVEINPUTXFORM", c.save_input_xform);
  return c;
}

int add_mmf(HmmSet& hs, const std::string& path) {
  for (size_t i = 0; i < hs.mmfs.size(); ++i)
    if (hs.mmfs[i].path == path) return static_cast<int>(i) + 1;
  hs.mmfs.push_back({path, false});
  return static_cast<int>(hs.mmfs.size());
}

void make_hmm_set(HmmSet& hs, const std::string& list_path) {
  for (const HmmListEntry& e : read_hmm_list(list_path)) {
    try {
      hs.add_hmm(e.logical, e.physical);
    } catch (HtkError& err) {
      err.wrap(7060, "InitHMMSet: Error in CreateHMM (list " + list_path + ")");
      throw;
    }
  }
}

void make_one_hmm(HmmSet& hs, const std::string& name) { hs.add_hmm(name, name); }

namespace {

// HTK ConcatFN: dir/name.ext with '/' added when needed.
std::string model_file_name(const std::string& dir, const std::string& name, const std::string& ext) {
  std::string f;
  if (!dir.empty()) f = dir.back() == '/' ? dir : dir + "/";
  f += name;
  if (!ext.empty()) f += "." + ext;
  return f;
}

// Sets the global covariance kind when every Gaussian has the same one
// (HTK SetCovKindUsage).
void set_cov_kind_usage(HmmSet& hs) {
  if (hs.opts.cov_kind != CovKind::Null || hs.kind == HSetKind::Discrete) return;
  std::set<CovKind> kinds;
  for (HmmDef* hmm : hs.physical_hmms())
    for (auto& s : hmm->states)
      if (s)
        for (auto& st : s->streams)
          for (auto& me : st.mix)
            if (me.pdf) kinds.insert(me.pdf->ckind);
  if (kinds.size() == 1) hs.opts.cov_kind = *kinds.begin();
}

void load_all(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext, const MmfConfig& cfg,
              Reporter* rep, bool adopt_models) {
  hs.kind = HSetKind::Plain;
  for (size_t i = 0; i < hs.mmfs.size(); ++i) {
    MmfFile& f = hs.mmfs[i];
    if (f.loaded) continue;
    MmfSource src(f.path, read_source_file(f.path, 7010, "LoadAllMacros: Can't open file"), cfg.natural_read_order);
    MmfParser(hs, src, rep).load_all_macros(static_cast<int>(i) + 1, cfg.allow_others, adopt_models);
    f.loaded = true;
  }
  for (MacroEntry* m : hs.table_order()) {
    if (m->type != 'h' || m->hmm->num_states != 0) continue;
    std::string fn = model_file_name(hmm_dir, m->name, hmm_ext);
    MmfSource src(fn, read_source_file(fn, 7010, "LoadHMMSet: Can't find file"),
                  cfg.natural_read_order);
    MmfParser(hs, src, rep).load_model_file(*m->hmm);
  }
  for (MacroEntry* m : hs.table_order())
    if ((m->type == 's' || m->type == 'm') && hs.kind == HSetKind::Plain) hs.kind = HSetKind::Shared;
  if (cfg.check) {
    try {
      check_hmm_set(hs);
    } catch (HtkError& e) {
      e.wrap(7031, "LoadHMMSet: Invalid HMM data");
      throw;
    }
  }
  hs.set_indexes();
  set_cov_kind_usage(hs);
}

}  // namespace

void load_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                  const MmfConfig& cfg, Reporter* rep) {
  load_all(hs, hmm_dir, hmm_ext, cfg, rep, false);
}

HmmSet load_hmm_set(const std::vector<std::string>& mmf_files, const std::string& hmm_list,
                    const MmfConfig& cfg, Reporter* rep) {
  HmmSet hs;
  for (const auto& f : mmf_files) add_mmf(hs, f);
  if (!hmm_list.empty()) make_hmm_set(hs, hmm_list);
  // Without a list, the set is every model the files define.
  load_all(hs, "", "", cfg, rep, hmm_list.empty());
  return hs;
}

HmmSet load_single_hmm(const std::vector<std::string>& mmf_files, const std::string& hmm_file,
                       const MmfConfig& cfg, Reporter* rep) {
  HmmSet hs;
  for (const auto& f : mmf_files) add_mmf(hs, f);
  std::string name = base_name(hmm_file);
  make_one_hmm(hs, strip_extension(name));
  load_all(hs, dir_of(hmm_file), extension_of(name), cfg, rep, false);
  return hs;
}

}  // namespace ghtk
