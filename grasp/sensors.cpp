#include "grasp/sensors.h"

#include <algorithm>
#include <cmath>

namespace ghtk::grasp {

namespace {

constexpr double kDt = 0.01;  // s, one frame

// Bend sensors (CyberGlove class).
constexpr double kAngleNoise = 0.004;     // rad, electronics
constexpr double kAngleStep = 2.2 / 255;  // rad, 8 bits over the calibrated span
constexpr double kAngleDrift = 0.012;     // rad, slow drift (warming, glove creeping)
constexpr double kAngleDriftTime = 4.0;   // s
constexpr double kAbductionCoupling = 0.12;  // abduction reading per rad of adjacent MCP flexion difference

// Capacitive pressure sensors.
constexpr double kTactileNoise = 0.15;      // psi
constexpr double kBaselineMax = 0.6;        // psi left after zeroing a session, at most
constexpr double kBaselineDrift = 0.25;     // psi (temperature)
constexpr double kBaselineDriftTime = 8.0;  // s
constexpr double kUnloadTime = 0.04;        // s, the foam recovering after unloading
constexpr double kCreepShare = 0.06;        // part of the load that follows slowly
constexpr double kCreepTime = 0.5;          // s
constexpr double kBendArtefact = 0.8;       // psi per rad of flexion under the patch
constexpr double kKnee = 40.0;              // psi, above which the dielectric saturates

// The joint each pressure patch bends with (the palm patches with the arch).
int joint_under(int sensor) {
  switch (sensor) {
    case kTipThumb: case kThumbDistalUlnar: case kThumbDistalRadial: return kThumbIp;
    case kTipIndex: case kIndexRadialMiddle: case kIndexRadialDistal: return kIndexPip;
    case kIndexRadialProximal: return kIndexMcp;
    case kTipMiddle: case kMiddleRadialMiddle: case kMiddleRadialDistal: return kMiddlePip;
    case kTipRing: return kRingPip;
    case kTipLittle: return kLittlePip;
    default: return kPalmArch;
  }
}

// Linear up to the knee, then compressing towards the full scale.
double saturate(double p) {
  if (p <= kKnee) return p;
  return kKnee + (kMaxPressure - kKnee) * std::tanh((p - kKnee) / (kMaxPressure - kKnee));
}

}  // namespace

GloveSession don_glove(const UserModel& user, Rng& rng, double variability) {
  GloveSession s;
  for (int j = 0; j < kAngles; ++j) {
    s.gain[j] = 1.0 + rng.normal(0.0, user.donning_gain);
    s.offset[j] = rng.normal(0.0, user.donning_offset);
  }
  for (auto& b : s.baseline) b = rng.uniform(0.0, kBaselineMax * variability);
  return s;
}

std::vector<Frame> read_sensors(const HandTrack& hand, const UserModel& user,
                                const GloveSession& session, Rng& rng, double v) {
  const size_t n = hand.angles.size();
  std::vector<Frame> out(n);
  Posture drift{};
  Pressures lagged{}, creep{}, wander{};
  const double unload = 1.0 - std::exp(-kDt / kUnloadTime);
  const double creep_rate = 1.0 - std::exp(-kDt / kCreepTime);
  for (size_t t = 0; t < n; ++t) {
    const Posture& q = hand.angles[t];
    for (int j = 0; j < kAngles; ++j) {
      double a = q[j];
      if (j >= kAbdThumbIndex && j <= kAbdRingLittle) {
        int k = j - kAbdIndexMiddle;  // the MCPs either side of the finger gap
        double left = k < 0 ? q[kThumbMcp] : q[kIndexMcp + 2 * k];
        a += kAbductionCoupling * (q[kIndexMcp + 2 * (k + 1)] - left);
      }
      drift[j] = rng.wander(drift[j], kAngleDrift * v, kAngleDriftTime / kDt);
      double r = session.gain[j] * a + session.offset[j] + drift[j] + rng.normal(0.0, kAngleNoise * v);
      out[t][j] = static_cast<float>(std::round(r / kAngleStep) * kAngleStep);
    }
    for (int s = 0; s < kTactile; ++s) {
      double p = user.coupling[s] * hand.pressure[t][s];
      // Loading compresses the foam at once; it recovers with a lag, and
      // part of the load creeps in and out slowly.
      lagged[s] = p >= lagged[s] ? p : lagged[s] + unload * (p - lagged[s]);
      creep[s] += creep_rate * (p - creep[s]);
      double load = (1.0 - kCreepShare) * lagged[s] + kCreepShare * creep[s];
      wander[s] = rng.wander(wander[s], kBaselineDrift * v, kBaselineDriftTime / kDt);
      double flex = std::max(0.0, q[joint_under(s)]);
      double r = saturate(load) + session.baseline[s] + wander[s] + kBendArtefact * v * flex +
                 rng.normal(0.0, kTactileNoise * v);
      out[t][kAngles + s] = static_cast<float>(std::clamp(r, 0.0, kMaxPressure));
    }
  }
  return out;
}

}  // namespace ghtk::grasp
