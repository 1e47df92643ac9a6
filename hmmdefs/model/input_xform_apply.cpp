#include "hmmdefs/model/input_xform_apply.h"

#include "htkio/base/error.h"

namespace ghtk {

FeatureXForm feature_xform(const InputXForm& x) {
  if (x.xform.blocks.size() != 1) raise_fatal(999, "Only full linear transforms currently supported");
  const XFormBlock& b = x.xform.blocks.front();
  FeatureXForm f;
  f.name = x.macro;
  f.kind = x.pkind;
  f.pre_qual = x.pre_qual;
  f.rows = b.rows;
  f.cols = b.cols;
  f.m = b.m;
  return f;
}

}  // namespace ghtk
