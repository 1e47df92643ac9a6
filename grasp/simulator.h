// The glove and tactile simulator: continuous grasp demonstrations of
// several users (rest, garbage actions, reach and grasp, hold, release)
// sampled at 100 Hz, with the annotator's labels. Each user records a
// training and a test session, putting the glove on for each. Everything
// is drawn from seeded generators (grasp/rng.h), so a seed gives the same
// captures on any machine.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "grasp/hand.h"
#include "grasp/segment.h"
#include "grasp/sensors.h"
#include "grasp/user.h"

namespace ghtk::grasp {

constexpr double kFrameRate = 100.0;  // Hz, the paper's capture rate

struct SimOptions {
  uint64_t seed = 1;
  int users = 4;
  int demos_per_user = 28;  // per set: the paper has 112 training and 112 test in all
  double variability = 1.0; // scales every user, demonstration and sensor variation
};

struct Capture {
  std::string name;  // u1_train_001 ...
  int user = 1;
  bool train = true;
  std::vector<Frame> frames;
  std::vector<Segment> labels;  // as annotated: SIL, GARB, grasp names, REL; covering all frames
  std::vector<Segment> truth;   // where the labels truly begin and end
};

// Grasp classes (indices into grasp_classes()) of each demonstration of a
// user's set: every class equally often, one to three per demonstration.
std::vector<std::vector<int>> plan_demonstrations(const SimOptions& opt, int user, bool train);

// One demonstration of a user in a session.
Capture simulate_demonstration(const SimOptions& opt, const UserModel& user,
                               const GloveSession& session, bool train, int index,
                               const std::vector<int>& grasps);

// All users' training and test demonstrations.
std::vector<Capture> simulate_corpus(const SimOptions& opt);

}  // namespace ghtk::grasp
