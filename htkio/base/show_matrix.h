// HMath's ShowVector and ShowTriMat: the trace dumps of vectors and
// triangular matrices ("%8.2f " values, at most max terms, "..." beyond).
#pragma once
#include <string>

namespace ghtk {

// "title\n   " then the first max_terms of v[0..n) and "\n".
std::string show_vector(const std::string& title, const float* v, int n, int max_terms);
// "title\n" then rows 1..max_rows of the n x n lower triangle packed by
// rows, each "   " and at most max_cols values.
std::string show_trimat(const std::string& title, const float* packed, int n, int max_cols,
                        int max_rows);

}  // namespace ghtk
