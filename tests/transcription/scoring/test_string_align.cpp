// HResults' DP string alignment (string_align): HTK's penalties and its
// tie-breaking, as HTK 3.4.1's HResults shows them (formats/hresults/t.txt),
// NIST's, and the free null class.
#include <gtest/gtest.h>

#include "transcription/scoring/string_align.h"

using namespace ghtk;

TEST(HResultsAlign, HtkPrefersSubstitutionThenInsertion) {
  // ref SIL CMF REL, test SIL PMF GARB REL: HTK aligns CMF with GARB
  // (substitution) and PMF as the insertion (formats/hresults/t.txt).
  Alignment a({0, 1, 2}, {0, 3, 4, 2}, -1, false);
  EXPECT_EQ(a.counts().hit, 2);
  EXPECT_EQ(a.counts().sub, 1);
  EXPECT_EQ(a.counts().ins, 1);
  auto p = a.path();
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[1].dir, AlignDir::Hor);
  EXPECT_EQ(p[1].test_index, 1);
  EXPECT_EQ(p[2].dir, AlignDir::Diag);
  EXPECT_EQ(p[2].ref_index, 1);
  EXPECT_EQ(p[2].test_index, 2);
}

TEST(HResultsAlign, TiesAsHtkAndNist) {
  // ref A B A, test A (HResults -t shows "REC:     A" and, with -n,
  // "REC: A     "): HTK prefers the diagonal at the last cell, NIST the
  // deletion.
  Alignment htk({1, 2, 1}, {1}, -1, false), nist({1, 2, 1}, {1}, -1, true);
  EXPECT_EQ(htk.counts().del, 2);
  EXPECT_EQ(htk.path().back().dir, AlignDir::Diag);
  EXPECT_EQ(htk.path().back().ref_index, 2);
  EXPECT_EQ(nist.counts().del, 2);
  EXPECT_EQ(nist.path().front().dir, AlignDir::Diag);
  EXPECT_EQ(nist.path().front().ref_index, 0);
}

TEST(HResultsAlign, NullClassIsFree) {
  Alignment a({1, 9, 2}, {9, 1, 2, 9}, 9, false);
  EXPECT_EQ(a.counts().hit, 2);
  EXPECT_EQ(a.counts().errors(), 0);
  Alignment empty({}, {}, 9, false);
  EXPECT_TRUE(empty.path().empty());
  Alignment ins_only({}, {1, 2}, 9, true);
  EXPECT_EQ(ins_only.counts().ins, 2);
}
