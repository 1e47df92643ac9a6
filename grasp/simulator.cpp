#include "grasp/simulator.h"

#include <algorithm>
#include <cmath>

#include "grasp/rng.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::grasp {

namespace {

// Stream keys: each random purpose gets its own generator.
enum Stream : uint64_t { kUserStream = 1, kPlanStream = 2, kDemoStream = 3, kGloveStream = 4 };

// Flexion joints (as opposed to abductions and the palm arch).
bool is_flexion(int j) { return j <= kLittlePip; }

int frames_for(double seconds) { return std::max(1, static_cast<int>(std::lround(seconds * kFrameRate))); }

// Minimum-jerk profile: smooth start and stop, as human reaching.
double min_jerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

// Builds one demonstration frame by frame: the noise-free posture and
// pressure tracks first, the sensor noise in a final pass.
class Demo {
 public:
  Demo(const SimOptions& opt, const UserModel& user, Rng& rng)
      : opt_(opt), user_(user), rng_(rng), cur_(user.rest) {}

  void silence(double seconds) {
    Posture rest = jittered(user_.rest, 0.05);
    int n = frames_for(seconds / user_.speed);
    int settle = std::min(n, frames_for(0.15));
    begin("SIL");
    move(rest, settle, nullptr, 0, 0);
    hold(n - settle);
  }

  // Finger movements without contact; some look like the start of a grasp.
  void garbage() {
    begin("GARB");
    int moves = 1 + static_cast<int>(rng_.below(3));
    for (int m = 0; m < moves; ++m) {
      Posture target;
      if (rng_.chance(0.1)) {
        const auto& g = user_.grasp[rng_.below(grasp_classes().size())];
        double f = rng_.uniform(0.3, 0.7);
        for (int j = 0; j < kAngles; ++j) target[j] = cur_[j] + f * (g[j] - cur_[j]);
      } else {
        // A fidget: one or two digits flex or stretch, the others stay.
        for (int j = 0; j < kAngles; ++j) target[j] = user_.rest[j] + rng_.normal(0.0, 0.04);
        int digits = 1 + static_cast<int>(rng_.below(2));
        for (int k = 0; k < digits; ++k) {
          int finger = static_cast<int>(rng_.below(5));  // thumb, index ... little
          int first = finger == 0 ? kThumbRot : kIndexMcp + 2 * (finger - 1);
          int last = finger == 0 ? kThumbIp : first + 1;
          double amount = rng_.chance(0.7) ? rng_.uniform(0.4, 1.0) : -rng_.uniform(0.2, 0.4);
          for (int j = first; j <= last; ++j) target[j] += amount;
        }
      }
      move(target, frames_for(rng_.uniform(0.25, 0.5) / user_.speed), nullptr, 0, 0);
      hold(frames_for(rng_.uniform(0.0, 0.2) / user_.speed));
    }
    move(jittered(user_.rest, 0.03), frames_for(rng_.uniform(0.2, 0.4) / user_.speed), nullptr, 0, 0);
  }

  // Reach and grasp, then hold; the contacts close near the end of the reach.
  void grasp(int cls) {
    const GraspClass& gc = grasp_classes()[cls];
    Posture target = user_.grasp[cls];
    double size = rng_.normal(0.0, 0.06 * opt_.variability);  // object size
    for (int j = 0; j < kAngles; ++j)
      target[j] += rng_.normal(0.0, user_.spread) + (is_flexion(j) ? size : 0.0);
    std::array<double, kTactile> pressure{};
    double force = user_.force * rng_.uniform(0.6, 1.4);
    for (const Contact& c : gc.contacts) {
      double p = std::clamp(c.reliability - user_.contact_slip, 0.05, 1.0);
      if (rng_.chance(p)) pressure[c.sensor] = c.psi * force * rng_.uniform(0.7, 1.3);
    }
    int reach = frames_for(rng_.uniform(0.3, 0.6) / user_.speed);
    // The grasp starts where the reach becomes visible, as an annotator
    // marks it: the first, slow part of the movement stays in the
    // preceding silence or garbage.
    begin(gc.name, static_cast<int>(angles_.size()) + reach / 6);
    int ramp = frames_for(rng_.uniform(0.06, 0.15) / user_.speed);
    int early = std::min(reach - 1, static_cast<int>(ramp * rng_.uniform(0.3, 1.0)));
    move(target, reach, &pressure, reach - early, ramp);
    Posture squeeze = target;
    for (int j = 0; j < kAngles; ++j)
      if (is_flexion(j)) squeeze[j] += 0.03;
    int hold_n = frames_for(rng_.uniform(0.4, 1.2) / user_.speed);
    move(squeeze, hold_n, &pressure, -early, ramp);
    held_ = pressure;
  }

  // Contacts open quickly while the hand opens back to rest.
  void release() {
    begin("REL");
    int n = frames_for(rng_.uniform(0.25, 0.45) / user_.speed);
    int drop = std::min(n, frames_for(rng_.uniform(0.05, 0.12) / user_.speed));
    Posture from = cur_, to = jittered(user_.rest, 0.05);
    // The release ends once the hand has nearly opened; the slow end of the
    // movement belongs to what follows.
    next_start_ = static_cast<int>(angles_.size()) + (3 * n) / 4;
    for (int i = 1; i <= n; ++i) {
      double s = min_jerk(static_cast<double>(i) / n);
      for (int j = 0; j < kAngles; ++j) cur_[j] = from[j] + s * (to[j] - from[j]);
      double env = i <= drop ? 1.0 - static_cast<double>(i) / drop : 0.0;
      push(env, &held_);
    }
  }

  Capture finish(std::string name, int user, bool train) {
    Capture c;
    c.name = std::move(name);
    c.user = user;
    c.train = train;
    // Each label runs to the start of the next one.
    for (size_t i = 0; i < labels_.size(); ++i)
      labels_[i].end = i + 1 < labels_.size() ? labels_[i + 1].start : static_cast<int>(angles_.size());
    c.labels = std::move(labels_);
    add_noise(c.frames);
    return c;
  }

 private:
  Posture jittered(const Posture& p, double sd) {
    Posture q = p;
    for (auto& v : q) v += rng_.normal(0.0, sd * opt_.variability);
    return q;
  }

  // A new label from the current frame (or from where the previous
  // segment asked its successor to start), or from frame `at`.
  void begin(const std::string& label) {
    begin(label, next_start_ >= 0 ? next_start_ : static_cast<int>(angles_.size()));
  }
  void begin(const std::string& label, int at) {
    next_start_ = -1;
    labels_.push_back({at, 0, label});
  }

  // Moves from the current posture to `to` in n frames. With a pressure
  // pattern, contact ramps up over `ramp` frames starting `onset` frames
  // after the move began (negative: the ramp began before this move).
  void move(const Posture& to, int n, const std::array<double, kTactile>* pressure, int onset,
            int ramp) {
    Posture from = cur_;
    for (int i = 1; i <= n; ++i) {
      double s = min_jerk(static_cast<double>(i) / n);
      for (int j = 0; j < kAngles; ++j) cur_[j] = from[j] + s * (to[j] - from[j]);
      double env = 0.0;
      if (pressure) env = std::clamp(static_cast<double>(i - onset) / std::max(1, ramp), 0.0, 1.0);
      push(env, pressure);
    }
  }
  void hold(int n) {
    for (int i = 0; i < n; ++i) push(0.0, nullptr);
  }
  void push(double env, const std::array<double, kTactile>* pressure) {
    angles_.push_back(cur_);
    std::array<double, kTactile> p{};
    if (pressure)
      for (int s = 0; s < kTactile; ++s) p[s] = env * (*pressure)[s];
    pressures_.push_back(p);
  }

  // Sensor noise: slow posture wander and white noise on the angles; slow
  // grip-force fluctuation, offsets and white noise on the pressures,
  // clipped to the sensors' range.
  void add_noise(std::vector<Frame>& out) {
    Posture wander{};
    std::array<double, kTactile> fluct{};
    const double a = 0.97;  // AR(1) coefficient: a wander of about 1/3 s
    const double k = std::sqrt(1.0 - a * a);
    out.resize(angles_.size());
    for (size_t t = 0; t < angles_.size(); ++t) {
      for (int j = 0; j < kAngles; ++j) {
        wander[j] = a * wander[j] + k * rng_.normal(0.0, user_.drift);
        out[t][j] = static_cast<float>(angles_[t][j] + wander[j] + rng_.normal(0.0, user_.angle_noise));
      }
      for (int s = 0; s < kTactile; ++s) {
        fluct[s] = a * fluct[s] + k * rng_.normal(0.0, 0.12 * opt_.variability);
        double p = pressures_[t][s] * (1.0 + fluct[s]) + user_.offset[s] +
                   rng_.normal(0.0, user_.tactile_noise);
        out[t][kAngles + s] = static_cast<float>(std::clamp(p, 0.0, kMaxPressure));
      }
    }
  }

  const SimOptions& opt_;
  const UserModel& user_;
  Rng& rng_;
  Posture cur_;
  std::array<double, kTactile> held_{};
  std::vector<Posture> angles_;
  std::vector<std::array<double, kTactile>> pressures_;
  std::vector<Segment> labels_;  // ends are set by finish()
  int next_start_ = -1;
};

}  // namespace

UserModel make_user(const SimOptions& opt, int user) {
  // Users differ in speed and care; the last is the least consistent, as
  // the paper's fourth user.
  static const double speed[] = {1.0, 0.85, 1.15, 0.92};
  static const double care[] = {0.8, 1.0, 1.15, 1.45};
  Rng rng(opt.seed, kUserStream, static_cast<uint64_t>(user));
  const double v = opt.variability;
  const double c = care[(user - 1) % 4] * v;
  UserModel u;
  u.id = user;
  u.speed = speed[(user - 1) % 4] * rng.uniform(0.95, 1.05);
  u.angle_noise = 0.02 * c;
  u.drift = 0.012 * c;
  u.spread = 0.07 * c;
  u.force = rng.uniform(0.8, 1.2);
  u.contact_slip = 0.08 * (c - 0.6);
  u.tactile_noise = 0.3 * c;
  Posture offset;
  for (int j = 0; j < kAngles; ++j) offset[j] = rng.normal(0.0, 0.04 * v);
  for (int j = 0; j < kAngles; ++j) u.rest[j] = rest_posture()[j] + offset[j];
  for (const GraspClass& g : grasp_classes()) {
    Posture p;
    for (int j = 0; j < kAngles; ++j) p[j] = g.posture[j] + offset[j] + rng.normal(0.0, 0.05 * c);
    u.grasp.push_back(p);
  }
  // The offsets belong to the sensors of the one glove all users wear.
  Rng glove(opt.seed, kGloveStream);
  for (auto& o : u.offset) o = glove.uniform(0.2, 0.8);
  return u;
}

std::vector<std::vector<int>> plan_demonstrations(const SimOptions& opt, int user, bool train) {
  const int n = opt.demos_per_user;
  const int classes = static_cast<int>(grasp_classes().size());
  Rng rng(opt.seed, kPlanStream, static_cast<uint64_t>(user), train ? 1 : 2);
  // Two grasps per demonstration on average: pairs of demonstrations take
  // 1+3, 2+2 or 3+1.
  std::vector<int> sizes;
  for (int i = 0; i + 1 < n; i += 2) {
    int a = 1 + static_cast<int>(rng.below(3));
    sizes.push_back(a);
    sizes.push_back(4 - a);
  }
  if (n % 2) sizes.push_back(2);
  // Every class equally often: whole shuffled rounds of the 14 classes.
  std::vector<int> order;
  while (static_cast<int>(order.size()) < 2 * n) {
    std::vector<int> round(classes);
    for (int k = 0; k < classes; ++k) round[k] = k;
    for (int k = classes - 1; k > 0; --k) std::swap(round[k], round[rng.below(k + 1)]);
    order.insert(order.end(), round.begin(), round.end());
  }
  std::vector<std::vector<int>> plan;
  size_t pos = 0;
  for (int s : sizes) {
    plan.emplace_back(order.begin() + pos, order.begin() + pos + s);
    pos += s;
  }
  return plan;
}

Capture simulate_demonstration(const SimOptions& opt, const UserModel& user, bool train,
                               int index, const std::vector<int>& grasps) {
  Rng rng(opt.seed, kDemoStream, static_cast<uint64_t>(user.id) * 2 + (train ? 0 : 1),
          static_cast<uint64_t>(index));
  Demo d(opt, user, rng);
  d.silence(rng.uniform(0.3, 0.7));
  for (size_t k = 0; k < grasps.size(); ++k) {
    int g = grasps[k];
    // The first demonstration always has garbage, so that even a small set
    // trains the GARB model.
    bool garbage = rng.chance(0.3);
    if (garbage || (index == 1 && k == 0)) d.garbage();
    d.grasp(g);
    d.release();
    if (rng.chance(0.25)) d.garbage();
    d.silence(rng.uniform(0.3, 0.9));
  }
  return d.finish(strf("u%d_%s_%03d", user.id, train ? "train" : "test", index), user.id, train);
}

std::vector<Capture> simulate_corpus(const SimOptions& opt) {
  if (opt.users < 1 || opt.demos_per_user < 1)
    raise(5020, "SimulateCorpus: need at least one user and one demonstration");
  if (!(opt.variability >= 0.0))
    raise(5020, "SimulateCorpus: variability must not be negative");
  std::vector<Capture> out;
  for (bool train : {true, false})
    for (int u = 1; u <= opt.users; ++u) {
      UserModel user = make_user(opt, u);
      auto plan = plan_demonstrations(opt, u, train);
      for (size_t i = 0; i < plan.size(); ++i)
        out.push_back(simulate_demonstration(opt, user, train, static_cast<int>(i) + 1, plan[i]));
    }
  return out;
}

}  // namespace ghtk::grasp
