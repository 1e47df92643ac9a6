// What the front end applies for a model set's input transform (HParm's
// SetInputXFormConfig): the matrix of its single block, its kind and
// whether it comes before the qualifiers.
#pragma once
#include "hmmdefs/model/input_xform.h"
#include "htkio/parm/feature_xform.h"

namespace ghtk {

// Throws HtkFatalError 999 "Only full linear transforms currently
// supported" for a transform of more than one block, as HTK does.
FeatureXForm feature_xform(const InputXForm& x);

}  // namespace ghtk
