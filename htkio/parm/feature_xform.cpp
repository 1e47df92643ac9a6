#include "htkio/parm/feature_xform.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

std::string kinds(ParmKind cur, ParmKind mat) {
  return "(" + kind_to_string(cur) + " " + kind_to_string(mat) + ")";
}

bool differ(ParmKind a, ParmKind b, ParmKind q) { return has(a, q) != has(b, q); }

}  // namespace

int FeatureXForm::output_size(ParmKind target) const {
  if (!pre_qual) return rows;
  return rows * (1 + has(target, HASDELTA) + has(target, HASACCS) + has(target, HASTHIRD));
}

void check_xform_source(const FeatureXForm& xf, ParmKind cur) {
  // HTK compares the base kinds bit by bit: the transform's bits must all
  // be in the data's.
  if ((base_kind(xf.kind) & base_kind(cur)) != base_kind(xf.kind))
    raise_fatal(6371, "AddQualifiers: Incorrect source parameter type " + kinds(cur, xf.kind));
  const std::string bad_quals = "AddQualifiers: Incorrect qualifiers in parameter type " + kinds(cur, xf.kind);
  if (differ(cur, xf.kind, HASENERGY) || differ(cur, xf.kind, HASZEROC)) raise_fatal(6371, bad_quals);
  if (xf.pre_qual && differ(cur, xf.kind, HASZEROM)) raise_fatal(6371, bad_quals);
}

void check_xform_final(const FeatureXForm& xf, ParmKind cur) {
  if (xf.kind != cur)
    raise_fatal(999, "Incorrect qualifiers in parameter type " + kinds(cur, xf.kind));
}

FrameMatrix apply_feature_xform(const FeatureXForm& xf, const FrameMatrix& in, int n_used) {
  if (xf.cols < n_used)
    raise_fatal(999, strf("ApplyStaticMat: Incorrect number of elements (%d %d)", n_used, xf.cols));
  const int n = static_cast<int>(in.rows());
  FrameMatrix out(n, xf.rows);
  for (int t = 0; t < n; ++t) {
    const float* x = in.row(t).data();
    for (int i = 0; i < xf.rows; ++i) {
      const float* a = xf.m.data() + size_t(i) * xf.cols;
      float sum = 0.0f;
      for (int k = 0; k < n_used; ++k) sum += a[k] * x[k];
      out(t, i) = sum;
    }
  }
  return out;
}

}  // namespace ghtk
