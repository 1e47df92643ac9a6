#include "grasp/user.h"

#include <algorithm>
#include <cmath>

#include "grasp/rng.h"

namespace ghtk::grasp {

namespace {
enum Stream : uint64_t { kUserStream = 1 };

// The flexion joints (as opposed to the abductions and the palm arch).
bool is_flexion(int j) { return j <= kLittlePip; }
bool is_abduction(int j) { return j >= kAbdThumbIndex && j <= kAbdRingLittle; }

// How differently two people relax their hands (rad, per joint).
constexpr double kRestSpread = 0.05;
// Spread of a person's habit of making a secondary contact of a grasp.
constexpr double kHabitSpread = 0.25;
// A careful person also makes the same contacts each time: a person of
// this posture consistency (rad) leans towards always or never making a
// secondary contact as p -> p^2 / (p^2 + (1-p)^2); one twice as
// consistent with exponent 4 instead of 2.
constexpr double kLeanConsistency = 0.085;
// The four users are the same people for every seed: their hands and
// habits are drawn from this fixed stream, the seed draws the sessions and
// demonstrations (the people of seed 1 before the users were fixed).
constexpr uint64_t kPeople = 1;
}  // namespace

const UserTraits& user_traits(int user) {
  // hand length, joint range, speed, consistency, rest curl, fidgets/s, grip force, style
  static const UserTraits traits[] = {
      {18.8, 1.00, 0.85, 0.045, 0.00, 0.15, 1.00, 0.16},  // fits the glove, calm, careful, deliberate, a way of his own
      {19.6, 0.95, 1.00, 0.070, 0.04, 0.35, 0.90, 0.15},  // a little less careful, a way of his own
      {17.6, 1.05, 1.20, 0.065, -0.03, 0.60, 1.10, 0.12}, // small hand, fast and restless
      {20.8, 0.90, 0.95, 0.050, 0.06, 0.35, 1.25, 0.10},  // large hand, careful, strong grip, textbook grasps
  };
  return traits[(user - 1) % 4];
}

UserModel make_user(int user, double variability) {
  Rng rng(kPeople, kUserStream, static_cast<uint64_t>(user));
  const double v = variability;
  UserModel u;
  u.id = user;
  u.traits = user_traits(user);
  const double size = kGloveHandLength / u.traits.hand_length_cm;  // > 1: a small hand
  const double misfit = std::abs(u.traits.hand_length_cm - kGloveHandLength) / kGloveHandLength;
  for (int j = 0; j < kAngles; ++j)
    u.rest[j] = rest_posture()[j] + (is_flexion(j) ? u.traits.rest_curl * v : 0.0) +
                rng.normal(0.0, kRestSpread * v);
  for (const GraspClass& g : grasp_classes()) {
    Posture p;
    for (int j = 0; j < kAngles; ++j) {
      double a = g.posture[j];
      // Wrapping an object takes more flexion the shorter the fingers are;
      // how far the fingers spread depends on the joints' range.
      if (is_flexion(j)) a *= 1.0 + v * (size - 1.0);
      if (is_abduction(j)) a *= 1.0 + v * (u.traits.joint_range - 1.0);
      p[j] = a + rng.normal(0.0, u.traits.style * v);
    }
    u.grasp.push_back(p);
    std::vector<double> habit;
    for (const Contact& c : g.contacts) {
      // Contacts every grasp of the class needs stay; the others depend on
      // the person.
      double h = c.reliability;
      if (h < 0.9) {
        // A person tends to hold an object the same way each time: the
        // habit leans towards always or never more than the population's
        // share does.
        h = std::clamp(h + rng.normal(0.0, kHabitSpread * v), 0.05, 0.95);
        const double lean = 2.0 * kLeanConsistency / u.traits.consistency;
        h = std::pow(h, lean) / (std::pow(h, lean) + std::pow(1.0 - h, lean));
      }
      habit.push_back(std::clamp(h, 0.02, 0.98));
    }
    u.contact_habit.push_back(habit);
  }
  for (auto& c : u.coupling) c = std::clamp(1.0 - v * rng.uniform(0.0, 3.5 * misfit), 0.4, 1.0);
  u.donning_offset = v * (0.01 + 0.25 * misfit);
  u.donning_gain = v * (0.01 + 0.2 * misfit);
  return u;
}

}  // namespace ghtk::grasp
