// HTK's log arithmetic (HMath): the numeric constants every module shares,
// and LAdd. Float twins are for the single-precision code paths where HTK
// keeps its scores in floats (the decoder's tokens); every value is exact
// in float, so a float and a double comparison agree.
#pragma once
#include <cmath>
#include <utility>

namespace ghtk {

constexpr double LZERO = -1.0e10;             // log(0)
constexpr double LSMALL = -0.5e10;            // log values below this count as LZERO
constexpr double MINEARG = -708.3;            // lowest exp() argument
constexpr double MINLARG = 2.45e-308;         // lowest log() argument
constexpr double MINMIX = 1.0e-5;             // mixture weights at or below this are unused
constexpr double LMINMIX = -11.5129254649702;  // log(MINMIX)
constexpr float LZEROF = static_cast<float>(LZERO);
constexpr float LSMALLF = static_cast<float>(LSMALL);

// HTK's LAdd: log(e^x + e^y), dropping the smaller term when it is more
// than log(-LZERO) below the larger; LZERO when both are below LSMALL.
inline double log_add(double x, double y) {
  static const double min_log_exp = -std::log(-LZERO);  // HTK's minLogExp
  if (x < y) std::swap(x, y);
  const double diff = y - x;
  if (diff < min_log_exp) return x < LSMALL ? LZERO : x;
  return x + std::log(1.0 + std::exp(diff));
}

}  // namespace ghtk
