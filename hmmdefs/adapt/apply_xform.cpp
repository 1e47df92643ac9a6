#include "hmmdefs/adapt/apply_xform.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

void apply_lin_xform(const LinXForm& xf, float* v, int n) {
  if (xf.vec_size != n)
    raise(999, strf("Transform dimension (%d) does not match mean dimension (%d)", xf.vec_size, n));
  const std::vector<float> in(v, v + n);
  for (size_t b = 0, cnt = 0; b < xf.blocks.size(); cnt += xf.blocks[b].rows, ++b) {
    const XFormBlock& A = xf.blocks[b];
    for (int i = 0; i < A.rows; ++i) {
      float tmp = 0;
      for (int j = 0; j < A.cols; ++j) tmp += A.m[i * A.cols + j] * in[cnt + j];
      v[cnt + i] = tmp;
    }
  }
  for (size_t i = 0; i < xf.bias.size(); ++i) v[i] += xf.bias[i];
}

void apply_lin_xform(const LinXForm& xf, std::vector<float>& v) {
  apply_lin_xform(xf, v.data(), static_cast<int>(v.size()));
}

void MeanStore::apply(const AdaptXForm& x) {
  restore();
  for (int c = 0; c < x.bclass->num_classes(); ++c) {
    const int n = x.assign[c];
    for (const ClassComponent& k : x.bclass->classes[c]) {
      original_.emplace(k.pdf, k.pdf->mean->v);
      if (n > 0 && (x.xkind == XFormKind::MllrMean || x.xkind == XFormKind::MllrCov))
        apply_lin_xform(x.xforms[n - 1], k.pdf->mean->v);
    }
  }
}

void MeanStore::restore() {
  for (auto& [pdf, mean] : original_) pdf->mean->v = mean;
}

const LinXForm* shared_feature_xform(const AdaptXForm& x) {
  if (x.xkind != XFormKind::Cmllr) return nullptr;
  int n = -1;
  for (int a : x.assign) {
    if (n >= 0 && a != n)
      raise(999, "HVite: CMLLR transforms that differ between base classes are not supported");
    n = a;
  }
  return n > 0 ? &x.xforms[n - 1] : nullptr;
}

}  // namespace ghtk
