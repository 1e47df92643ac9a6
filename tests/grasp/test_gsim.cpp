#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "grasp/capture_io.h"
#include "grasp/hand.h"
#include "grasp/simulator.h"
#include "grasp/user.h"
#include "htkio/base/error.h"
#include "tests/support/testing.h"

using namespace ghtk;
using namespace ghtk::grasp;

namespace {
SimOptions small(uint64_t seed) {
  SimOptions o;
  o.seed = seed;
  o.demos_per_user = 7;
  return o;
}
bool is_grasp(const std::string& l) { return l != "SIL" && l != "GARB" && l != "REL"; }
int class_index(const std::string& name) {
  for (size_t i = 0; i < grasp_classes().size(); ++i)
    if (grasp_classes()[i].name == name) return static_cast<int>(i);
  return -1;
}
// Mean pressure of a sensor over the last half of a grasp segment (the hold).
double hold_mean(const Capture& c, const Segment& s, int sensor) {
  int from = (s.start + s.end) / 2;
  double sum = 0;
  for (int t = from; t < s.end; ++t) sum += c.frames[t][kAngles + sensor];
  return sum / (s.end - from);
}
}  // namespace

TEST(GSim, TaxonomyHasTheFourteenGraspsInHmmListOrder) {
  std::string names;
  for (const auto& g : grasp_classes()) names += g.name + " ";
  EXPECT_EQ(names, "PoS PoH PoI PoE PoD Lat Tpd TVI TVII PMF CMF Tip PE Add ");
  EXPECT_EQ(csv_header().substr(0, 10), "thumb_rot,");
  EXPECT_NE(csv_header().find(",palm_arch,palm_distal_radial,"), std::string::npos);
}

TEST(GSim, SameSeedSameBytesOtherSeedOtherBytes) {
  auto a = simulate_corpus(small(7)), b = simulate_corpus(small(7)), c = simulate_corpus(small(8));
  ASSERT_EQ(a.size(), 56u);  // 4 users x 7 demonstrations x 2 sets
  EXPECT_EQ(labels_mlf(a), labels_mlf(b));
  EXPECT_EQ(capture_csv(a[5]), capture_csv(b[5]));
  EXPECT_NE(capture_csv(a[5]), capture_csv(c[5]));
}

TEST(GSim, LabelsCoverEveryFrameInTheGrammarsShape) {
  for (const Capture& c : simulate_corpus(small(3))) {
    ASSERT_FALSE(c.labels.empty());
    EXPECT_EQ(c.labels.front().label, "SIL");
    EXPECT_EQ(c.labels.back().label, "SIL");
    EXPECT_EQ(c.labels.front().start, 0);
    EXPECT_EQ(c.labels.back().end, static_cast<int>(c.frames.size()));
    for (size_t i = 0; i < c.labels.size(); ++i) {
      EXPECT_LT(c.labels[i].start, c.labels[i].end) << c.name;
      if (i) {
        EXPECT_EQ(c.labels[i].start, c.labels[i - 1].end) << c.name;
      }
      // Every grasp is followed by its release.
      if (is_grasp(c.labels[i].label)) {
        ASSERT_LT(i + 1, c.labels.size());
        EXPECT_EQ(c.labels[i + 1].label, "REL") << c.name;
      }
    }
  }
}

TEST(GSim, EveryGraspEquallyOftenPerUserAndSet) {
  std::map<std::string, int> count;
  for (const Capture& c : simulate_corpus(small(5)))
    for (const Segment& s : c.labels)
      if (is_grasp(s.label)) ++count[s.label + (c.train ? "/train/" : "/test/") + std::to_string(c.user)];
  EXPECT_EQ(count.size(), 14u * 2 * 4);
  for (const auto& [k, n] : count) EXPECT_EQ(n, 1) << k;  // 7 demos x 2 grasps = 14
}

TEST(GSim, SensorRangesAreSane) {
  for (const Capture& c : simulate_corpus(small(11)))
    for (const Frame& f : c.frames) {
      for (int j = 0; j < kAngles; ++j) {
        EXPECT_GT(f[j], -1.0f);
        EXPECT_LT(f[j], 2.5f);  // radians
      }
      for (int s = kAngles; s < kChannels; ++s) {
        EXPECT_GE(f[s], 0.0f);
        EXPECT_LE(f[s], static_cast<float>(kMaxPressure));
      }
    }
}

TEST(GSim, ContactPatternsFollowTheTaxonomy) {
  SimOptions o;
  o.demos_per_user = 14;
  // Per class: how often each sensor is clearly pressed during the hold.
  std::map<std::string, std::array<int, kTactile>> pressed;
  std::map<std::string, int> seen;
  double silence_max = 0;
  for (const Capture& c : simulate_corpus(o))
    for (const Segment& s : c.labels) {
      if (s.label == "SIL")
        for (int t = s.start; t < s.end; ++t)
          for (int k = 0; k < kTactile; ++k)
            silence_max = std::max(silence_max, double(c.frames[t][kAngles + k]));
      if (!is_grasp(s.label)) continue;
      ++seen[s.label];
      for (int k = 0; k < kTactile; ++k) pressed[s.label][k] += hold_mean(c, s, k) > 4.0;
    }
  auto share = [&](const char* g, int k) { return double(pressed[g][k]) / seen[g]; };
  // No contact at rest: offsets and noise only.
  EXPECT_LT(silence_max, 4.0);
  for (int k : {kPalmDistalRadial, kPalmDistalUlnar, kPalmProximalRadial, kPalmProximalUlnar})
    EXPECT_GT(share("PoS", k), 0.65) << k;
  EXPECT_GT(share("PoE", kPalmDistalRadial), 0.65);
  EXPECT_GT(share("PoE", kPalmProximalRadial), 0.65);
  EXPECT_EQ(share("PoE", kPalmDistalUlnar), 0.0);
  EXPECT_EQ(share("PoE", kPalmProximalUlnar), 0.0);
  EXPECT_GT(share("PoH", kPalmDistalRadial), 0.65);
  EXPECT_GT(share("PoH", kPalmDistalUlnar), 0.65);
  EXPECT_EQ(share("PoH", kPalmProximalRadial), 0.0);
  EXPECT_GT(share("Lat", kIndexRadialMiddle), 0.65);
  EXPECT_GT(share("Lat", kTipThumb), 0.65);
  EXPECT_EQ(share("Lat", kTipIndex), 0.0);
  EXPECT_GT(share("Add", kMiddleRadialMiddle), 0.65);
  EXPECT_EQ(share("Add", kTipThumb), 0.0);
}

// A careful user makes the same secondary contacts each time: user 1
// (consistency 0.045 rad) leans further towards always or never than user
// 2 (0.070 rad), both further than the taxonomy's reliabilities.
TEST(GSim, CarefulUsersMakeTheSameContactsMoreSurely) {
  auto certainty = [](const UserModel& u, bool population) {
    double sum = 0;
    int n = 0;
    for (size_t g = 0; g < grasp_classes().size(); ++g)
      for (size_t k = 0; k < grasp_classes()[g].contacts.size(); ++k) {
        double r = grasp_classes()[g].contacts[k].reliability;
        if (r >= 0.9) continue;
        sum += std::abs((population ? r : u.contact_habit[g][k]) - 0.5);
        ++n;
      }
    return sum / n;
  };
  UserModel u1 = make_user(1, 1.0), u2 = make_user(2, 1.0);
  EXPECT_GT(certainty(u1, false), certainty(u2, false));
  EXPECT_GT(certainty(u2, false), certainty(u2, true));
}

TEST(GSim, TVIandTVIIandAddDifferMoreInContactThanInShape) {
  const auto& g = grasp_classes();
  auto shape = [&](int a, int b) {
    double d = 0;
    for (int j = 0; j < kAngles; ++j) d += std::abs(g[a].posture[j] - g[b].posture[j]);
    return d;
  };
  int tvi = class_index("TVI"), tvii = class_index("TVII"), add = class_index("Add"),
      pos = class_index("PoS"), lat = class_index("Lat");
  EXPECT_LT(shape(tvi, tvii), 0.5 * shape(pos, lat));
  EXPECT_LT(shape(tvii, add), 0.5 * shape(pos, lat));
}

TEST(GSim, ToolWritesCorpusAndRejectsBadOptions) {
  test::TempDir dir;
  auto r = test::run(test::tool("GSim") + " -n 2 -u 1 -s 4 out", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::slurp(dir / "out/train.scp"), "out/csv/u1_train_001.csv\nout/csv/u1_train_002.csv\n");
  std::string mlf = test::slurp(dir / "out/ref.mlf");
  EXPECT_EQ(mlf.substr(0, 31), "#!MLF!#\n\"*/u1_train_001.lab\"\n0 ");
  std::string csv = test::slurp(dir / "out/csv/u1_test_002.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), csv_header());

  r = test::run(test::tool("GSim") + " -n 0 bad", dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("out of range in option -n"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  r = test::run(test::tool("GSim") + " -n 2", dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("one output directory expected"), std::string::npos) << r.err;
}

TEST(GSim, VariabilityZeroGivesTheTaxonomysNoiseFreeHand) {
  SimOptions o = small(2);
  o.variability = 0.0;
  for (const Capture& c : simulate_corpus(o)) {
    // The opening silence is at rest, read to within the glove's 8-bit
    // quantisation (2.2 rad / 255: half a step is 0.0043 rad); the
    // abduction sensors also bend with the fingers (cross-coupling), so
    // only the flexions and the palm arch read the posture itself.
    for (int t = 0; t < 15; ++t)
      for (int j = 0; j < kAngles; ++j) {
        if (j >= kAbdThumbIndex && j <= kAbdRingLittle) continue;
        ASSERT_NEAR(c.frames[t][j], rest_posture()[j], 0.0044) << c.name << " " << t;
      }
  }
  o.variability = -1.0;
  EXPECT_EQ(test::expect_htk_error([&] { simulate_corpus(o); }).code(), 5020);
}
