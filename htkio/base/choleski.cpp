#include "htkio/base/choleski.h"

#include <cmath>
#include <cstddef>

namespace ghtk {

bool choleski(const float* c, int n, std::vector<double>& L) {
  L.assign(size_t(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = c[size_t(i) * (i + 1) / 2 + j];
      for (int k = 0; k < j; ++k) sum -= L[i * n + k] * L[j * n + k];
      if (i == j && sum <= 0.0) return false;
      if (i == j) {
        sum = std::sqrt(sum);
      } else {
        if (L[j * n + j] == 0.0) return false;
        sum /= L[j * n + j];
      }
      L[i * n + j] = sum;
    }
  return true;
}

float choleski_log_det(const std::vector<double>& L, int n) {
  float ldet = 0.0f;
  for (int j = 0; j < n; ++j) ldet = float(ldet + std::log(L[j * n + j]));
  return float(2.0 * ldet);
}

}  // namespace ghtk
