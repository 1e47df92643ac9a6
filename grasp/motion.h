// The true hand of a demonstration, gesture by gesture: rest with fidgets,
// garbage actions (finger motions in the air, touching or pushing things),
// the reach with its preshape, the closing onto the object, the hold, the
// release. It also records where each label truly begins (the fingers
// starting to close on the object, the grip letting go, ...), which the
// annotator then marks with some jitter (annotation.h).
#pragma once
#include <string>
#include <vector>

#include "grasp/rng.h"
#include "grasp/segment.h"
#include "grasp/sensors.h"
#include "grasp/user.h"

namespace ghtk::grasp {

class HandMotion {
 public:
  HandMotion(const UserModel& user, Rng& rng, double variability);

  // SIL: the hand returns to the user's relaxed posture and rests there,
  // with the user's small fidgets, for about `seconds`.
  void rest(double seconds);
  // GARB: one or two actions that are not grasps.
  void garbage();
  // The reach and preshape (still in the current label), then the grasp
  // label from the moment the fingers start closing onto the object; the
  // contacts close it, the grip builds up and holds.
  void grasp(int cls);
  // REL: from the moment the grip starts letting go (the pressure falls
  // first, then the fingers open) until the hand has opened off the object.
  void release();

  const HandTrack& track() const { return track_; }
  // The labels as they truly are (each runs to the next one's start).
  std::vector<Segment> true_labels() const;

 private:
  Posture jittered(const Posture& p, double sd);
  int frames(double seconds) const;  // at the user's speed
  void begin(const std::string& label);
  void move(const Posture& to, int n);
  void push(const Pressures& p);
  void touch();
  void finger_motion();

  const UserModel& user_;
  Rng& rng_;
  double v_;
  Posture cur_;
  Pressures grip_{};  // pressures of the held object
  HandTrack track_;
  std::vector<Segment> labels_;
};

}  // namespace ghtk::grasp
