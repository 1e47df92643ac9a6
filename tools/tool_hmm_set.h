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
};

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep);

// save_hmm_set, a failure ending in the tool's own frame as in HTK (HCompV
// 2011 and HInit 2111 "SaveModel: SaveHMMSet failed", HRest 2211 "HRest:
// SaveHMMSet failed", HHEd 2611 "DoEdit: SaveHMMSet failed").
void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame);

}  // namespace ghtk
