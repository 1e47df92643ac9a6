// The simulated demonstrators: each user's hand (size, joint ranges, rest
// posture), habits (speed, consistency, fidgeting, grip force, personal
// way of holding each object) and how the one glove of the experiment fits
// that hand. recipes/grasp/README.md gives every value and its reason.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "grasp/hand.h"

namespace ghtk::grasp {

// What distinguishes the four users of the experiment (fixed, not drawn).
struct UserTraits {
  double hand_length_cm;  // wrist crease to middle fingertip
  double joint_range;     // flexion range relative to the average hand
  double speed;           // movement speed; durations are divided by it
  double consistency;     // rad: demonstration-to-demonstration posture change
  double rest_curl;       // rad: flexion of the relaxed hand beyond the average rest
  double fidget_rate;     // small finger movements per second of rest
  double grip_force;      // relative grip force
  double style;           // rad: how far the user's way of holding each object is from the taxonomy's
};

// The traits of user 1..4 (users beyond 4 reuse them cyclically).
const UserTraits& user_traits(int user);

// The glove was made for this hand length; a hand that fits it worse moves
// the bend sensors off its joints each time the glove is put on.
constexpr double kGloveHandLength = 19.0;  // cm

struct UserModel {
  int id = 1;
  UserTraits traits{};
  Posture rest{};              // the user's relaxed hand
  std::vector<Posture> grasp;  // per grasp class: this hand on the class's objects
  // Per grasp class and contact of its pattern: how likely this user makes
  // that contact (the personal way of holding the object).
  std::vector<std::vector<double>> contact_habit;
  // Per tactile sensor: the share of the contact pressure the sensor patch
  // receives on this hand (a patch placed for a 19 cm hand sits partly off
  // the pad of a smaller or larger one).
  std::array<double, kTactile> coupling{};
  // Bend-sensor misplacement on this hand: the spread of the calibration
  // error each time the glove is put on (rad) and of its gain error.
  double donning_offset = 0.0;
  double donning_gain = 0.0;
};

// User 1..4 (the same people for every corpus seed).
UserModel make_user(int user, double variability);

}  // namespace ghtk::grasp
