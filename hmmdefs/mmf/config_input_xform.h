// The input transform a configuration names with MATTRANFN, read as HParm
// reads it when the front end starts (HTK's LoadMat: LoadInputXForm with no
// model set), and its meeting with a model set's own (SetParmHMMSet).
#pragma once
#include <string>

#include "hmmdefs/model/hmmset.h"
#include "htkio/base/config.h"

namespace ghtk {

// Null when MATTRANFN is not set. The macro is named after the file (path
// dropped). A file that cannot be opened: HtkFatalError 7035 "Failed to
// find macroname NAME"; a bad header: load_standalone_xform's 999s.
InputXFormPtr load_config_input_xform(const Config& cfg);

// SetParmHMMSet with a configured transform `cfg_xf` (not null): a set with
// a transform of another name is refused (HtkFatalError 6396 "Incompatible
// XForm macros in MMF and config file A and B"); one of the same name is
// assumed compatible: the text of HTK's non-fatal error 6396 then goes to
// *assumed for the caller to print; a set without one must match its
// MMFIDMASK (6396) and takes it as a loaded ~j macro, so that saving the
// set refers to it as HTK does. cfg_file is MATTRANFN as given.
void set_parm_hmm_set(HmmSet& hs, const InputXFormPtr& cfg_xf, const std::string& cfg_file,
                      std::string* assumed);

}  // namespace ghtk
