#include "grasp/simulator.h"

#include "grasp/annotation.h"
#include "grasp/motion.h"
#include "grasp/rng.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk::grasp {

namespace {
// Stream keys: each random purpose gets its own generator.
enum Stream : uint64_t { kPlanStream = 2, kDemoStream = 3, kSessionStream = 4 };
}  // namespace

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

Capture simulate_demonstration(const SimOptions& opt, const UserModel& user,
                               const GloveSession& session, bool train, int index,
                               const std::vector<int>& grasps) {
  Rng rng(opt.seed, kDemoStream, static_cast<uint64_t>(user.id) * 2 + (train ? 0 : 1),
          static_cast<uint64_t>(index));
  HandMotion hand(user, rng, opt.variability);
  hand.rest(rng.uniform(0.3, 0.6));
  for (size_t k = 0; k < grasps.size(); ++k) {
    // The first two demonstrations always have garbage before the first
    // grasp and after the last release, so that even a small set trains
    // every state of the GARB model.
    bool sure = index <= 2;
    if (rng.chance(0.15) || (sure && k == 0)) hand.garbage();
    hand.grasp(grasps[k]);
    hand.release();
    if (rng.chance(0.3) || (sure && k + 1 == grasps.size())) hand.garbage();
    hand.rest(rng.uniform(0.3, 0.9));
  }
  Capture c;
  c.name = strf("u%d_%s_%03d", user.id, train ? "train" : "test", index);
  c.user = user.id;
  c.train = train;
  c.truth = hand.true_labels();
  c.labels = annotate(c.truth, kAnnotationJitter * opt.variability, rng);
  c.frames = read_sensors(hand.track(), user, session, rng, opt.variability);
  return c;
}

std::vector<Capture> simulate_corpus(const SimOptions& opt) {
  if (opt.users < 1 || opt.demos_per_user < 1)
    raise(5020, "SimulateCorpus: need at least one user and one demonstration");
  if (!(opt.variability >= 0.0))
    raise(5020, "SimulateCorpus: variability must not be negative");
  std::vector<Capture> out;
  for (bool train : {true, false})
    for (int u = 1; u <= opt.users; ++u) {
      UserModel user = make_user(u, opt.variability);
      // The glove is put on afresh for each session.
      Rng donning(opt.seed, kSessionStream, static_cast<uint64_t>(u), train ? 1 : 2);
      GloveSession session = don_glove(user, donning, opt.variability);
      auto plan = plan_demonstrations(opt, u, train);
      for (size_t i = 0; i < plan.size(); ++i)
        out.push_back(
            simulate_demonstration(opt, user, session, train, static_cast<int>(i) + 1, plan[i]));
    }
  return out;
}

}  // namespace ghtk::grasp
