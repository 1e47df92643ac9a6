#include "htkio/coding/lpc.h"

namespace ghtk {

void autocorrelate(const float* s, int frame_size, int order, float* r) {
  for (int i = 0; i <= order; ++i) {
    float sum = 0.0f;
    for (int j = 0; j < frame_size - i; ++j) sum += s[j] * s[j + i];
    r[i] = sum;
  }
}

float durbin(const float* r, int order, float* a, float* k, float* scratch) {
  float e = r[0];
  float* next = scratch;
  for (int i = 1; i <= order; ++i) {
    float ki = r[i];
    for (int j = 1; j < i; ++j) ki = ki + a[j - 1] * r[i - j];
    ki = ki / e;
    if (k) k[i - 1] = ki;
    e *= 1 - ki * ki;
    next[i - 1] = -ki;
    for (int j = 1; j < i; ++j) next[j - 1] = a[j - 1] - ki * a[i - j - 1];
    for (int j = 1; j <= i; ++j) a[j - 1] = next[j - 1];
  }
  return e;
}

void lpc_to_cepstrum(const float* a, float* c, int num_ceps) {
  for (int n = 1; n <= num_ceps; ++n) {
    float sum = 0.0f;
    for (int i = 1; i < n; ++i) sum = sum + (n - i) * a[i - 1] * c[n - i - 1];
    c[n - 1] = -(a[n - 1] + sum / n);
  }
}

}  // namespace ghtk
