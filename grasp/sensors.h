// The sensors between the true hand and a capture: the data glove's bend
// sensors (calibration error from putting the glove on, cross-coupling of
// the abduction sensors, slow drift, noise, 8-bit quantisation) and the
// capacitive pressure sensors (how well each patch sits on this hand,
// viscoelastic lag and creep, baseline left after zeroing and its drift,
// bending artefact, noise, saturation). recipes/grasp/README.md gives every
// value and its reason.
#pragma once
#include <array>
#include <vector>

#include "grasp/hand.h"
#include "grasp/rng.h"
#include "grasp/user.h"

namespace ghtk::grasp {

using Pressures = std::array<double, kTactile>;  // psi
using Frame = std::array<float, kChannels>;

// The true hand, frame by frame at 100 Hz: joint angles and the pressure
// on each sensor's pad.
struct HandTrack {
  std::vector<Posture> angles;
  std::vector<Pressures> pressure;
};

// One putting-on of the glove (a recording session): the bend sensors'
// calibration error and the pressure sensors' baseline after zeroing.
struct GloveSession {
  Posture gain{}, offset{};
  Pressures baseline{};
};

GloveSession don_glove(const UserModel& user, Rng& rng, double variability);

// The capture of a track: what the sensors read, clipped to their ranges.
std::vector<Frame> read_sensors(const HandTrack& hand, const UserModel& user,
                                const GloveSession& session, Rng& rng, double variability);

}  // namespace ghtk::grasp
