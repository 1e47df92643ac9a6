// Linear prediction as HSigP computes it, in single precision: the
// autocorrelation of a frame, Durbin's recursion to predictor (LPC) and
// reflection coefficients, LPC to cepstra. 0-based arrays: a[i-1] is HTK's
// a[i]. `scratch` is caller-owned work space of at least `order` floats, so
// the per-frame loop does not allocate.
#pragma once

namespace ghtk {

// r[0..order]: r[0] the frame energy, r[i] the lag-i autocorrelation.
void autocorrelate(const float* s, int frame_size, int order, float* r);
// Durbin's recursion on r[0..order] (r[0] = energy E): fills the predictor
// a[0..order) and, when k is not null, the reflection coefficients; returns
// the residual energy.
float durbin(const float* r, int order, float* a, float* k, float* scratch);
// c[0..num_ceps) from a[0..num_ceps) (num_ceps <= order of a).
void lpc_to_cepstrum(const float* a, float* c, int num_ceps);

}  // namespace ghtk
