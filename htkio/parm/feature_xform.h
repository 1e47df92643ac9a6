// The linear transform HParm applies to every observation vector when a
// model set carries an input transform or the configuration names one
// (MATTRANFN): HTK's MatTran with its matPK and preQual. HParm multiplies
// each vector by the matrix only: a bias (<OFFSET>) and <LOGDET> of the
// transform play no part here (HERest adds the log determinant to its
// total likelihood itself).
//
// With pre_qual the matrix maps the statics (with energy / c0) before any
// _D/_A/_T are computed from them; otherwise it maps the final vector.
// Arithmetic in single precision in HTK's order, so values match HTK's.
#pragma once
#include <string>
#include <vector>

#include "htkio/parm/parm.h"
#include "htkio/parm/parmkind.h"

namespace ghtk {

struct FeatureXForm {
  std::string name;       // the ~j macro's name, for messages
  ParmKind kind = 0;      // the kind of the vectors it applies to (matPK)
  bool pre_qual = false;  // applied to the statics before the qualifiers
  int rows = 0, cols = 0;
  std::vector<float> m;   // rows x cols, row-major

  // The size of the converted vectors of kind `target` (HTK's tgtUsed).
  int output_size(ParmKind target) const;
};

// AddQualifiers' checks before anything is transformed: `cur` is the kind of
// the data after deleting qualifiers and changing the base kind. HtkFatalError
// 6371 "Incorrect source parameter type" when the base kinds differ, 6371
// "Incorrect qualifiers in parameter type" when _E or _0 differ (and _Z too
// for a pre_qual transform).
void check_xform_source(const FeatureXForm& xf, ParmKind cur);

// The check before a transform of the final vector: its kind must be that
// of the qualified data exactly (HtkFatalError 999).
void check_xform_final(const FeatureXForm& xf, ParmKind cur);

// ApplyStaticMat: every row of `in` (n_used columns used) times the matrix,
// summed in float. HTK only warns when n_used differs from the matrix's
// columns and then reads n_used of them; fewer columns than n_used would make
// it read beyond the matrix, which we refuse (HtkFatalError 999).
FrameMatrix apply_feature_xform(const FeatureXForm& xf, const FrameMatrix& in, int n_used);

}  // namespace ghtk
