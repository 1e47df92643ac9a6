// HTK's constants as HMath defines them: its PI and 2 PI are rounded to 15
// digits, and coding must use the same values to give HTK's numbers.
#pragma once

namespace ghtk {

constexpr double kHtkPi = 3.14159265358979;
constexpr double kHtkTwoPi = 6.28318530717959;

}  // namespace ghtk
