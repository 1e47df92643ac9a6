// A small deterministic random generator for the glove simulator. The
// standard library's distributions are implementation-defined, so the
// simulator draws from its own: the same seed gives the same bytes with
// any compiler.
#pragma once
#include <cstdint>

namespace ghtk::grasp {

class Rng {
 public:
  // Seeds from any number of keys (seed, user, set, demonstration ...), so
  // each demonstration has its own independent stream.
  explicit Rng(uint64_t key0, uint64_t key1 = 0, uint64_t key2 = 0, uint64_t key3 = 0);

  uint64_t next();
  // Uniform in [0, 1).
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Integer in [0, n).
  uint64_t below(uint64_t n);
  // Standard normal (Box-Muller, second value cached).
  double normal();
  double normal(double mean, double sd) { return mean + sd * normal(); }
  bool chance(double p) { return uniform() < p; }
  // One step of a slow random wander (first-order autoregressive) of
  // standard deviation sd and time constant `frames`: the next value after x.
  double wander(double x, double sd, double frames);

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace ghtk::grasp
