#include "grasp/rng.h"

#include <cmath>
#include <initializer_list>

namespace ghtk::grasp {

namespace {
// SplitMix64: spreads the keys over the xoshiro state.
uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(uint64_t key0, uint64_t key1, uint64_t key2, uint64_t key3) {
  uint64_t x = key0;
  for (uint64_t k : {key1, key2, key3}) x = splitmix(x) ^ (k * 0xd1342543de82ef95ULL);
  for (auto& s : s_) s = splitmix(x);
}

// xoshiro256**
uint64_t Rng::next() {
  uint64_t result = rotl(s_[1] * 5, 7) * 9;
  uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return (next() >> 11) * 0x1.0p-53; }

uint64_t Rng::below(uint64_t n) { return n == 0 ? 0 : next() % n; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  double u2 = uniform();
  double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

double Rng::wander(double x, double sd, double frames) {
  double a = std::exp(-1.0 / frames);
  return a * x + std::sqrt(1.0 - a * a) * normal(0.0, sd);
}

}  // namespace ghtk::grasp
