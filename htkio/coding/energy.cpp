#include "htkio/coding/energy.h"

#include <cmath>

#include "htkio/base/log_math.h"

namespace ghtk {

float log_energy(float e) { return e < MINLARG ? LZEROF : float(std::log(double(e))); }

void normalise_log_energy(float* e, long n, int step, float sil_floor, float scale) {
  if (n <= 0) return;
  float max = e[0];
  for (long i = 1; i < n; ++i)
    if (e[i * step] > max) max = e[i * step];
  const float min = float(max - (sil_floor * std::log(10.0)) / 10.0);
  for (long i = 0; i < n; ++i) {
    float& x = e[i * step];
    if (x < min) x = min;
    x = float(1.0 - (max - x) * scale);
  }
}

}  // namespace ghtk
