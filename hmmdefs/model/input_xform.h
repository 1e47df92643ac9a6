// An input transform of a model set (HTK's InputXForm, macro ~j): a linear
// transform of the observation vectors, with an optional bias, that a
// model set carries in its global options (<INPUTXFORM>). HHEd's XF
// attaches one; MMFs carry it as `~j "name"` before `~o`.
//
// Numbers are stored as HTK stores them (single precision) so that
// writing reproduces HTK's files digit for digit.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/model/lin_xform.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

// HTK's InputXForm.
struct InputXForm {
  std::string macro;          // ~j name, "" when only inline
  std::string mmf_id_mask;    // <MMFIDMASK>
  ParmKind pkind = 0;         // the kind of the data it applies to
  bool pre_qual = false;      // <PREQUAL>: applied before the qualifiers
  LinXForm xform;
  // HTK's nUse: > 0 when written as a macro reference in the options.
  int nuse = 0;
  // The MMF the macro belongs to (1-based); kLoadedFidx for a transform
  // read from its own file (HHEd's XF), which goes to the first MMF.
  int fidx = 0;
  static constexpr int kLoadedFidx = -2;
};
using InputXFormPtr = std::shared_ptr<InputXForm>;

}  // namespace ghtk
