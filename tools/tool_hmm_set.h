// The model set a tool starts from (-H files, an HMM list, -d dir, -x ext)
// loaded as HTK's tools do in Initialise: a failure of the list ends in the
// tool's own frame "Initialise: MakeHMMSet failed", a failure of the model
// files in "Initialise: LoadHMMSet failed", both with the tool's code
// (HVite 3228, HERest 2321, HHEd 2628), so the exit status is HTK's.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/mmf/mmf.h"

namespace ghtk {

struct ToolHmmSource {
  std::vector<std::string> mmf_files;  // -H
  std::string hmm_list;
  std::string hmm_dir, hmm_ext;        // -d, -x
  bool reads_observations = true;      // false for HHEd
};

// HTK's SetParmHMMSet on a set with an input transform: only one full
// block is taken (HtkError 999), and the transform's MMFIDMASK must match
// the set's <HMMSETID> if it has one (6396). Our observation readers do not apply
// input transforms yet, so a tool reading observations refuses such a set
// (999) instead of decoding without it.
void check_input_xform(const HmmSet& hs, bool reads_observations);

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep);

// save_hmm_set, a failure ending in the tool's own frame as in HTK (HCompV
// 2011 and HInit 2111 "SaveModel: SaveHMMSet failed", HRest 2211 "HRest:
// SaveHMMSet failed", HHEd 2611 "DoEdit: SaveHMMSet failed").
void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame);

}  // namespace ghtk
