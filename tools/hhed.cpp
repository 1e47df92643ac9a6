#include "tools/hhed.h"

#include <algorithm>

#include "hmmdefs/edit/hmm_edit.h"
#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/files.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {
namespace {

void print_loaded(const HmmSet& hs, Reporter& r) {
  int max_states = 0, max_mixes = 0;
  for (const HmmDef* h : hs.physical_hmms()) {
    max_states = std::max(max_states, h->num_states);
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (const StreamElem& se : h->states[i]->streams)
        max_mixes = std::max(max_mixes, se.num_mix());
  }
  r.printf("HHEd\n %d/%d Models Loaded [%d states max, %d mixes max]\n", hs.num_logical(),
           hs.num_physical(), max_states, max_mixes);
}

}  // namespace

void run_hhed(const HHEdJob& job, const Config& cfg, Reporter& r) {
  cfg.mark_seen("HPARM");  // HHEd initialises HParm, as HTK's does
  const MmfConfig mcfg = MmfConfig::from_config(cfg);
  const std::string script = read_source_file(job.script_file, 2610, "DoEdit: Can't open file");
  HmmSet hs;
  hs.allow_tee = true;  // HTK loads these sets with tee models allowed
  load_tool_hmm_set(hs, {job.mmf_files, job.hmm_list, job.hmm_dir, job.hmm_ext, &cfg}, mcfg, 2628, r);
  if (r.trace() != 0) print_loaded(hs, r);
  EditSettings es;
  es.use_leaf_stats = cfg.bool_or("HHED", "USELEAFSTATS", true);
  es.apply_var_floor = cfg.bool_or("HHED", "APPLYVFLOOR", true);
  es.mmf_id_mask = cfg.string_or("HHED", "MMFIDMASK", "*");
  es.tied_mix_name = cfg.string_or("HHED", "TIEDMIXNAME", "TM");
  es.out_dir = job.out_dir;
  HmmEditor ed(hs, r, es);
  ed.run_script(script, job.script_file);
  if (ed.saves_models()) {  // HTK's RC leaves the models unsaved
    if (r.tracing(7)) r.print("\nSaving new HMM files ...\n");
    ed.finish();
    if (!job.out_mmf.empty()) save_in_one_file(hs, job.out_mmf);
    save_tool_hmm_set(hs, job.out_dir, job.out_ext, job.binary || mcfg.save_binary, mcfg, 2611,
                      "DoEdit: SaveHMMSet failed");
  }
  if (r.tracing(7)) r.print("Edit Complete\n");
}

}  // namespace ghtk
