// The model set a tool starts from (-H files, an HMM list, -d dir, -x ext)
// loaded as HTK's tools do in Initialise: a failure of the list ends in the
// tool's own frame "Initialise: MakeHMMSet failed", a failure of the model
// files in "Initialise: LoadHMMSet failed", both with the tool's code
// (HVite 3228, HERest 2321, HHEd 2628), so the exit status is HTK's.
#pragma once
#include <string>
#include <vector>

#include <optional>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/parm/feature_xform.h"

namespace ghtk {

struct ToolHmmSource {
  std::vector<std::string> mmf_files;  // -H
  std::string hmm_list;
  std::string hmm_dir, hmm_ext;        // -d, -x
  // The front end's configuration: its MATTRANFN meets the set's own
  // transform (adopt_config_xform).
  const Config* config = nullptr;
};

// HTK's SetParmHMMSet on a set with an input transform (every tool, HHEd
// too, as LoadHMMSet calls it): only one full block is taken (HtkError
// 999), and the transform's MMFIDMASK must match the set's <HMMSETID> if
// it has one (6396).
void check_input_xform(const HmmSet& hs);

// The configuration's MATTRANFN, if set, loaded and met with the set's
// transform as HTK's SetParmHMMSet does (config_input_xform.h), HTK's
// non-fatal 6396 printed on stderr. Afterwards hs.input_xform is the
// transform the front end applies (of a set with a transform of the same
// name, the set's own: HTK applies the configured copy, assumed equal).
void adopt_config_xform(HmmSet& hs, const Config& cfg);

// What the front end applies to the observations read for `hs`: its input
// transform's matrix, or nothing.
std::optional<FeatureXForm> observation_xform(const HmmSet& hs);
// For a tool without models (HCopy, HList): MATTRANFN's, or nothing.
std::optional<FeatureXForm> observation_xform(const Config& cfg);
inline const FeatureXForm* xform_ptr(const std::optional<FeatureXForm>& x) {
  return x ? &*x : nullptr;
}

void load_tool_hmm_set(HmmSet& hs, const ToolHmmSource& src, const MmfConfig& cfg, int code,
                       Reporter& rep);

// save_hmm_set, a failure ending in the tool's own frame as in HTK (HCompV
// 2011 and HInit 2111 "SaveModel: SaveHMMSet failed", HRest 2211 "HRest:
// SaveHMMSet failed", HHEd 2611 "DoEdit: SaveHMMSet failed").
void save_tool_hmm_set(HmmSet& hs, const std::string& hmm_dir, const std::string& hmm_ext,
                       bool binary, const MmfConfig& cfg, int code, const char* frame);

}  // namespace ghtk
