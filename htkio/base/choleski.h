// HTK's Choleski decomposition (HMath), shared by the trainers' covariance
// inversion and the VQ codebooks' full-covariance gConst.
#pragma once
#include <vector>

namespace ghtk {

// The lower-triangular factor L (n x n, row major, in double) of the
// symmetric matrix given as its lower triangle packed by rows ((i,j), j <=
// i, at i*(i+1)/2 + j). False when the matrix is not positive definite.
bool choleski(const float* packed, int n, std::vector<double>& L);
// HTK's CovDet from the factor: 2 sum log L(j,j), the logs summed in float.
float choleski_log_det(const std::vector<double>& L, int n);

}  // namespace ghtk
