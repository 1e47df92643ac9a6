// HLStats' statistics engine on hand-made label lists: the sentence frame
// (start and end labels), unknown labels, durations, counts order, and the
// bigram counts in HTK's table order.
#include <gtest/gtest.h>

#include "transcription/statistics/bigram_counts.h"
#include "transcription/statistics/label_stats.h"

using namespace ghtk;

namespace {

LabelInventory words(const std::vector<std::string>& names) {
  LabelInventory inv;
  for (size_t i = 0; i < names.size(); ++i) {
    inv.logical.push_back(names[i]);
    inv.physical.push_back(names[i]);
    inv.physical_of.push_back(static_cast<int>(i));
  }
  return inv;
}

LabelList labels(const std::vector<std::string>& names) {
  LabelList ll;
  int64_t t = 0;
  for (const auto& n : names) {
    ll.labels.push_back({t, t + 100000, n, {}, {}, {}});
    t += 100000;
  }
  return ll;
}

TEST(LabelStats, SentencesAreFramedByStartAndEnd) {
  LabelStatsOptions o;
  o.bigram = true;
  LabelStats st(words({"b", "!EXIT", "a", "!ENTER"}), o);
  ASSERT_EQ(st.size(), 4);
  EXPECT_EQ(st.name(1), "!ENTER");
  EXPECT_EQ(st.name(2), "a");
  EXPECT_EQ(st.name(4), "!EXIT");
  st.add(labels({"!ENTER", "a", "zz", "b", "!EXIT"}));
  st.add(labels({"a"}));
  EXPECT_EQ(st.count(1), 2);
  EXPECT_EQ(st.count(2), 2);
  EXPECT_EQ(st.count(4), 2);
  auto f = st.bigrams().by_previous(st.size());
  ASSERT_EQ(f[1].size(), 1u);  // !ENTER -> a, twice
  EXPECT_EQ(f[1][0].count, 2);
  ASSERT_EQ(f[2].size(), 2u);  // a -> zz ("!NULL", 0) and a -> !EXIT; zz -> b is dropped
  EXPECT_TRUE(f[3].size() == 1u && f[3][0].word == 4);  // b -> !EXIT
  EXPECT_EQ(st.durations().find("           a       2    10.0    10.0    10.0\n") != std::string::npos, true)
      << st.durations();
}

TEST(LabelStats, CountsListLowestFirstTiesByLaterName) {
  LabelStats st(words({"a", "b", "c", "!ENTER", "!EXIT"}), {});
  st.add(labels({"a", "b", "a"}));
  EXPECT_EQ(st.logical_counts(1),
            "\nLogical Model Counts:\n       Label   LCount   PCount\n"
            "           c        0        0\n       !EXIT        1        0\n"
            "           b        1        1\n      !ENTER        1        0\n");
}

TEST(BigramCounts, FollowersInDescendingBucketOrder) {
  BigramCounts c;
  c.add(3, 1);
  c.add(2, 1);
  c.add(2, 1);
  c.add(5, 0);  // after "!NULL": left out
  auto f = c.by_previous(5);
  ASSERT_EQ(f[1].size(), 2u);
  // bucket(w, p) = ((w << 16) + p) mod 87793: (3, 1) -> 21023, (2, 1) -> 43280
  EXPECT_EQ(f[1][0].word, 2);
  EXPECT_EQ(f[1][0].count, 2);
  EXPECT_EQ(f[1][1].word, 3);
  EXPECT_TRUE(f[0].empty());
  EXPECT_EQ(c.num_pairs(), 3u);
}

}  // namespace
