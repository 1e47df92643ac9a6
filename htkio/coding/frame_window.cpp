#include "htkio/coding/frame_window.h"

#include <cmath>

#include "htkio/coding/htk_math.h"

namespace ghtk {

void zero_mean_frame(float* s, int n) {
  float sum = 0.0f;
  for (int i = 0; i < n; ++i) sum += s[i];
  const float off = sum / n;
  for (int i = 0; i < n; ++i) s[i] -= off;
}

void pre_emphasise(float* s, int n, float k) {
  for (int i = n - 1; i >= 1; --i) s[i] -= s[i - 1] * k;
  s[0] = float(s[0] * (1.0 - k));
}

std::vector<float> hamming_window(int n) {
  std::vector<float> w(n);
  const float a = float(kHtkTwoPi / (n - 1));
  for (int i = 1; i <= n; ++i) w[i - 1] = float(0.54 - 0.46 * std::cos(double(a * (i - 1))));
  return w;
}

}  // namespace ghtk
