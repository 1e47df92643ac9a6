// The glove and tactile simulator: continuous grasp demonstrations of
// several users (rest, reach and grasp, hold, release, garbage finger
// motions and silences) sampled at 100 Hz, with their ground-truth labels.
// Everything is drawn from seeded generators, so a seed gives the same
// captures on any machine.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "grasp/hand.h"
#include "grasp/segment.h"

namespace ghtk::grasp {

constexpr double kFrameRate = 100.0;  // Hz, the paper's capture rate

struct SimOptions {
  uint64_t seed = 1;
  int users = 4;
  int demos_per_user = 28;  // per set: the paper has 112 training and 112 test in all
  double variability = 1.0; // scales every user, demonstration and sensor variation
};

using Frame = std::array<float, kChannels>;

struct Capture {
  std::string name;  // u1_train_001 ...
  int user = 1;
  bool train = true;
  std::vector<Frame> frames;
  std::vector<Segment> labels;  // SIL, GARB, grasp names, REL; covering all frames
};

// One demonstrator's habits: own hand shapes, speed, noise and grip force.
struct UserModel {
  int id = 1;
  Posture rest{};
  std::vector<Posture> grasp;  // per grasp class
  double speed = 1.0;          // durations are divided by it
  double angle_noise = 0.02;   // rad, white sensor noise
  double drift = 0.01;         // rad, slow posture wander
  double spread = 0.05;        // rad, demonstration-to-demonstration posture change
  double force = 1.0;          // grip force scale
  double contact_slip = 0.0;   // extra chance of missing a contact
  std::array<double, kTactile> offset{};  // psi, per-sensor offsets
  double tactile_noise = 0.3;  // psi
};

UserModel make_user(const SimOptions& opt, int user);

// Grasp classes (indices into grasp_classes()) of each demonstration of a
// user's set: every class equally often, one to three per demonstration.
std::vector<std::vector<int>> plan_demonstrations(const SimOptions& opt, int user, bool train);

Capture simulate_demonstration(const SimOptions& opt, const UserModel& user, bool train,
                               int index, const std::vector<int>& grasps);

// All users' training and test demonstrations.
std::vector<Capture> simulate_corpus(const SimOptions& opt);

}  // namespace ghtk::grasp
