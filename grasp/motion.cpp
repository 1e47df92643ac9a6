#include "grasp/motion.h"

#include <algorithm>
#include <cmath>

namespace ghtk::grasp {

namespace {

constexpr double kDt = 0.01;  // s, one frame

// The reach: the fingers open past the object during the first part of
// the reach and close onto it; they aim beyond its surface, so contact
// stops them while still moving.
constexpr double kOvershoot = 0.3;      // aimed closure beyond the surface, relative to the opening
constexpr double kSqueeze = 0.04;       // rad of extra flexion as the grip builds
constexpr double kForceTime = 0.06;     // s, time constant of the grip force's rise
constexpr double kGripWander = 0.08;    // relative slow fluctuation of the grip force
constexpr double kLiftOff = 0.2;        // share of the opening after which the contacts are gone
// The joints' range of flexion (rad): a finger extends at most about 25
// degrees beyond straight and flexes at most about 110 degrees.
constexpr double kMostExtended = -0.45, kMostFlexed = 1.9;
// Rest: slow postural sway (rad) and its time constant (s).
constexpr double kSway = 0.015, kSwayTime = 1.0;

// Minimum-jerk profile: smooth start and stop, as human movements.
double min_jerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

bool is_flexion(int j) { return j <= kLittlePip; }
bool is_thumb(int j) { return j <= kThumbIp; }

// The flexion joints of a digit (0 thumb ... 4 little finger).
std::pair<int, int> digit_joints(int digit) {
  if (digit == 0) return {kThumbRot, kThumbIp};
  int first = kIndexMcp + 2 * (digit - 1);
  return {first, first + 1};
}

}  // namespace

HandMotion::HandMotion(const UserModel& user, Rng& rng, double variability)
    : user_(user), rng_(rng), v_(variability), cur_(user.rest) {}

int HandMotion::frames(double seconds) const {
  return std::max(1, static_cast<int>(std::lround(seconds / kDt / user_.traits.speed)));
}

Posture HandMotion::jittered(const Posture& p, double sd) {
  Posture q = p;
  for (auto& x : q) x += rng_.normal(0.0, sd * v_);
  return q;
}

void HandMotion::begin(const std::string& label) {
  labels_.push_back({static_cast<int>(track_.angles.size()), 0, label});
}

void HandMotion::push(const Pressures& p) {
  for (int j = 0; j < kAngles; ++j)
    if (is_flexion(j)) cur_[j] = std::clamp(cur_[j], kMostExtended, kMostFlexed);
  track_.angles.push_back(cur_);
  track_.pressure.push_back(p);
}

void HandMotion::move(const Posture& to, int n) {
  Posture from = cur_;
  for (int i = 1; i <= n; ++i) {
    double s = min_jerk(static_cast<double>(i) / n);
    for (int j = 0; j < kAngles; ++j) cur_[j] = from[j] + s * (to[j] - from[j]);
    push({});
  }
}

void HandMotion::rest(double seconds) {
  begin("SIL");
  Posture relaxed = jittered(user_.rest, 0.03);
  move(relaxed, frames(rng_.uniform(0.35, 0.55)));
  Posture sway{};
  int fidget = 0, length = 1, digit = 0;
  double amount = 0.0;
  for (int i = 0, n = frames(seconds); i < n; ++i) {
    for (auto& s : sway) s = rng_.wander(s, kSway * v_, kSwayTime / kDt);
    if (fidget == 0 && rng_.chance(user_.traits.fidget_rate * v_ * kDt)) {
      fidget = length = frames(rng_.uniform(0.4, 0.8));
      digit = static_cast<int>(rng_.below(5));
      amount = rng_.uniform(0.03, 0.08) * (rng_.chance(0.7) ? 1.0 : -1.0);
    }
    for (int j = 0; j < kAngles; ++j) cur_[j] = relaxed[j] + sway[j];
    if (fidget > 0) {
      double bump = 0.5 * (1.0 - std::cos(2.0 * M_PI * (length - fidget) / length));
      auto [first, last] = digit_joints(digit);
      for (int j = first; j <= last; ++j) cur_[j] += amount * bump;
      --fidget;
    }
    push({});
  }
}

void HandMotion::garbage() {
  begin("GARB");
  int actions = rng_.chance(0.35) ? 2 : 1;
  for (int a = 0; a < actions; ++a) {
    double u = rng_.uniform();
    if (u < 0.5) touch();
    else finger_motion();
  }
}

// Garbage actions end where they end: the hand's way back to rest is part
// of the rest that follows (or of the next reach).

// Scratching, gesturing, playing with the fingers: one to three digits
// flex (or stretch) and come part of the way back, once or twice.
void HandMotion::finger_motion() {
  Posture base = cur_, target = cur_;
  for (int k = 0, digits = 1 + static_cast<int>(rng_.below(3)); k < digits; ++k) {
    auto [first, last] = digit_joints(static_cast<int>(rng_.below(5)));
    double amount = rng_.chance(0.7) ? rng_.uniform(0.5, 1.0) : -rng_.uniform(0.25, 0.45);
    for (int j = first; j <= last; ++j) target[j] += amount;
  }
  Posture back = target;
  for (int r = 0, reps = 1 + static_cast<int>(rng_.below(2)); r < reps; ++r) {
    double f = rng_.uniform(0.3, 0.7);
    for (int j = 0; j < kAngles; ++j) back[j] = target[j] + f * (base[j] - target[j]);
    move(target, frames(rng_.uniform(0.2, 0.35)));
    move(jittered(back, 0.03), frames(rng_.uniform(0.2, 0.35)));
  }
}

// Touching, pushing or tapping an object or the table: a brief light
// contact on one to three pads, the hand in no grasp's shape.
void HandMotion::touch() {
  Posture target = cur_;
  for (int j = 0; j < kAngles; ++j) target[j] += rng_.normal(0.0, (is_flexion(j) ? 0.2 : 0.08) * v_);
  move(target, frames(rng_.uniform(0.25, 0.45)));
  Pressures p{};
  for (int k = 0, pads = 1 + static_cast<int>(rng_.below(3)); k < pads; ++k) {
    double u = rng_.uniform();
    int s = u < 0.5   ? kTipThumb + static_cast<int>(rng_.below(5))
            : u < 0.8 ? kPalmDistalRadial + static_cast<int>(rng_.below(4))
                      : kIndexRadialProximal + static_cast<int>(rng_.below(7));
    p[s] = rng_.uniform(3.0, 15.0) * user_.traits.grip_force;
  }
  const int ramp = 3, fall = 4;
  for (int i = 0, on = frames(rng_.uniform(0.15, 0.4)); i < on; ++i) {
    Pressures q{};
    for (int s = 0; s < kTactile; ++s) q[s] = p[s] * std::min(1.0, (i + 1.0) / ramp);
    push(q);
  }
  for (int i = 1; i <= fall; ++i) {
    Pressures q{};
    for (int s = 0; s < kTactile; ++s) q[s] = p[s] * (1.0 - static_cast<double>(i) / fall);
    push(q);
  }
  // The fingers lift off the surface.
  for (int j = 0; j < kAngles; ++j)
    if (is_flexion(j)) target[j] -= rng_.uniform(0.0, 0.15);
  move(target, frames(rng_.uniform(0.15, 0.3)));
}

void HandMotion::grasp(int cls) {
  const GraspClass& gc = grasp_classes()[cls];
  // This object and this time: its size beyond the class's typical one
  // changes how far the fingers close.
  double object = rng_.normal(0.0, 0.05 * v_);
  Posture surface = user_.grasp[cls];
  for (int j = 0; j < kAngles; ++j)
    surface[j] += rng_.normal(0.0, user_.traits.consistency * v_) + (is_flexion(j) ? object : 0.0);
  // The reach: the arm carries the hand while the fingers stay; they open
  // only where they are more closed than the object allows, then close
  // onto it in one movement.
  double open = rng_.uniform(0.15, 0.3);
  Posture aperture = cur_;
  bool opens = false;
  for (int j = 0; j < kAngles; ++j) {
    double clear = surface[j] - open * (is_thumb(j) ? 0.5 : 1.0);
    if (is_flexion(j) && aperture[j] > clear) aperture[j] = clear, opens = true;
  }
  for (int i = 0, n = frames(rng_.uniform(0.2, 0.4)); i < n; ++i) push({});
  if (opens) move(aperture, frames(rng_.uniform(0.15, 0.25)));
  int closing = frames(rng_.uniform(0.35, 0.5));
  // The grasp, as the annotator sees it on the video, begins with the
  // fingers closing onto the object.
  begin(gc.name);
  for (int i = 1; i <= closing; ++i) {
    double s = std::min(1.0, min_jerk(static_cast<double>(i) / closing) * (1.0 + kOvershoot));
    for (int j = 0; j < kAngles; ++j) cur_[j] = aperture[j] + s * (surface[j] - aperture[j]);
    if (s >= 1.0) break;
    push({});
  }
  // The contacts this user makes this time; the first stops the fingers.
  struct Touch { int sensor; double psi; int onset; };
  std::vector<Touch> touches;
  double force = user_.traits.grip_force * rng_.uniform(0.85, 1.15);
  for (size_t k = 0; k < gc.contacts.size(); ++k) {
    const Contact& c = gc.contacts[k];
    bool made = rng_.chance(user_.contact_habit[cls][k]);
    if (!made && !(touches.empty() && k + 1 == gc.contacts.size())) continue;
    int onset = c.reliability >= 0.9 ? static_cast<int>(rng_.below(3)) : 2 + static_cast<int>(rng_.below(7));
    touches.push_back({c.sensor, c.psi * force * rng_.uniform(0.8, 1.2), onset});
  }
  int first = touches.front().onset;
  for (const Touch& t : touches) first = std::min(first, t.onset);
  const double rise = kForceTime / user_.traits.speed / kDt;  // frames
  double wander = 0.0;
  for (int i = 0, n = frames(rng_.uniform(0.5, 1.3)); i < n; ++i) {
    wander = rng_.wander(wander, kGripWander * v_, 0.3 / kDt);
    Pressures p{};
    for (const Touch& t : touches) {
      int since = i - (t.onset - first);
      if (since >= 0) p[t.sensor] = t.psi * (1.0 - std::exp(-(since + 1) / rise)) * (1.0 + wander);
    }
    double level = (1.0 - std::exp(-(i + 1) / rise)) * (1.0 + wander);
    for (int j = 0; j < kAngles; ++j) cur_[j] = surface[j] + (is_flexion(j) ? kSqueeze * level : 0.0);
    push(p);
    grip_ = p;
  }
}

void HandMotion::release() {
  begin("REL");
  Posture from = cur_, open = cur_;
  double wide = rng_.uniform(0.25, 0.4);
  for (int j = 0; j < kAngles; ++j)
    if (is_flexion(j)) open[j] -= wide * (is_thumb(j) ? 0.5 : 1.0);
  // The grip force goes first: the fingers relax their pressure before
  // they visibly open.
  for (int i = 1, n = frames(rng_.uniform(0.06, 0.1)); i <= n; ++i) {
    Pressures p{};
    for (int k = 0; k < kTactile; ++k) p[k] = grip_[k] * std::exp(-i / (kForceTime / kDt));
    push(p);
  }
  for (int k = 0; k < kTactile; ++k) grip_[k] = track_.pressure.back()[k];
  for (int i = 1, n = frames(rng_.uniform(0.3, 0.45)); i <= n; ++i) {
    double s = min_jerk(static_cast<double>(i) / n);
    for (int j = 0; j < kAngles; ++j) cur_[j] = from[j] + s * (open[j] - from[j]);
    double left = std::max(0.0, 1.0 - s / kLiftOff);
    Pressures p{};
    for (int k = 0; k < kTactile; ++k) p[k] = left * grip_[k];
    push(p);
  }
  grip_ = {};
}

std::vector<Segment> HandMotion::true_labels() const {
  std::vector<Segment> out = labels_;
  for (size_t i = 0; i < out.size(); ++i)
    out[i].end = i + 1 < out.size() ? out[i + 1].start : static_cast<int>(track_.angles.size());
  return out;
}

}  // namespace ghtk::grasp
