#include "htkio/base/show_matrix.h"

#include "htkio/base/strings.h"

namespace ghtk {

std::string show_vector(const std::string& title, const float* v, int n, int max_terms) {
  std::string out = title + "\n   ";
  const int shown = n > max_terms ? max_terms : n;
  for (int i = 0; i < shown; ++i) out += strf("%8.2f ", double(v[i]));
  if (shown < n) out += "...";
  return out + "\n";
}

std::string show_trimat(const std::string& title, const float* packed, int n, int max_cols,
                        int max_rows) {
  std::string out = title + "\n";
  const int rows = n > max_rows ? max_rows : n;
  for (int i = 0; i < rows; ++i) {
    out += "   ";
    const int cols = i + 1 > max_cols ? max_cols : i + 1;
    for (int j = 0; j < cols; ++j) out += strf("%8.2f ", double(packed[size_t(i) * (i + 1) / 2 + j]));
    if (cols < i + 1) out += "...";
    out += "\n";
  }
  if (rows < n) out += "   ...\n";
  return out;
}

}  // namespace ghtk
