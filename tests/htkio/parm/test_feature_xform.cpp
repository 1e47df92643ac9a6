// The front end's input transform (HParm's MatTran) on small hand-made
// tables: values by hand, where it is applied (before or after the
// qualifiers), the output size, and AddQualifiers' kind checks.
#include <gtest/gtest.h>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/parm/feature_xform.h"
#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;

namespace {

FeatureXForm swap_and_sum(ParmKind kind, bool pre_qual) {
  // Rows: (x1, x0) and x0 + x1.
  FeatureXForm x;
  x.name = "t";
  x.kind = kind;
  x.pre_qual = pre_qual;
  x.rows = 3;
  x.cols = 2;
  x.m = {0, 1, 1, 0, 1, 1};
  return x;
}

Observations user(std::initializer_list<std::initializer_list<float>> rows, ParmKind kind = USER) {
  Observations o;
  o.kind = kind;
  o.sample_period = 100000;
  o.data.resize(rows.size(), rows.begin()->size());
  int r = 0;
  for (auto row : rows) {
    int c = 0;
    for (float v : row) o.data(r, c++) = v;
    ++r;
  }
  return o;
}

}  // namespace

TEST(FeatureXForm, MultipliesTheFinalVector) {
  const FeatureXForm x = swap_and_sum(USER, false);
  const Observations out = convert_observations(user({{1, 2}, {3, 5}}), USER, Config{}, "f", &x);
  ASSERT_EQ(out.dim(), 3);
  EXPECT_EQ(out.kind, ParmKind(USER));
  EXPECT_FLOAT_EQ(out.data(0, 0), 2);
  EXPECT_FLOAT_EQ(out.data(0, 1), 1);
  EXPECT_FLOAT_EQ(out.data(0, 2), 3);
  EXPECT_FLOAT_EQ(out.data(1, 2), 8);
}

TEST(FeatureXForm, AfterTheQualifiersTheDeltasAreTransformedToo) {
  // USER_D target from USER: deltas of (1,2),(3,5) with window 2 and the
  // edge frames repeated are (6, 9) / 10 on both rows; the 2x4 transform
  // keeps the second static and the second delta.
  FeatureXForm x;
  x.kind = USER | HASDELTA;
  x.rows = 2;
  x.cols = 4;
  x.m = {0, 1, 0, 0, 0, 0, 0, 1};
  const Observations out =
      convert_observations(user({{1, 2}, {3, 5}}), USER | HASDELTA, Config{}, "f", &x);
  ASSERT_EQ(out.dim(), 2);
  EXPECT_FLOAT_EQ(out.data(0, 0), 2);
  EXPECT_FLOAT_EQ(out.data(0, 1), 0.9f);
  EXPECT_FLOAT_EQ(out.data(1, 1), 0.9f);
}

TEST(FeatureXForm, BeforeTheQualifiersTheDeltasAreOfTheTransformedStatics) {
  const FeatureXForm x = swap_and_sum(USER, true);
  EXPECT_EQ(x.output_size(USER | HASDELTA | HASACCS), 9);
  const Observations out =
      convert_observations(user({{1, 2}, {3, 5}}), USER | HASDELTA, Config{}, "f", &x);
  ASSERT_EQ(out.dim(), 6);
  // Statics (2,1,3) and (5,3,8); deltas (1+2)(t1 - t0)/10 on both rows.
  EXPECT_FLOAT_EQ(out.data(0, 2), 3);
  EXPECT_FLOAT_EQ(out.data(1, 0), 5);
  EXPECT_FLOAT_EQ(out.data(0, 3), 0.9f);
  EXPECT_FLOAT_EQ(out.data(0, 5), 1.5f);
}

TEST(FeatureXForm, KindsAreCheckedAsAddQualifiersChecksThem) {
  auto fails = [](ParmKind xkind, bool pre, ParmKind data, ParmKind tgt) {
    FeatureXForm x = swap_and_sum(xkind, pre);
    // Fatal on the spot, as HTK's HError: no caller adds a frame.
    EXPECT_THROW(convert_observations(user({{1, 2}}, data), tgt, Config{}, "f", &x), HtkFatalError);
    return expect_htk_error(
        [&] { convert_observations(user({{1, 2}}, data), tgt, Config{}, "f", &x); });
  };
  HtkError e = fails(MFCC, false, USER, USER);
  EXPECT_EQ(e.code(), 6371);
  EXPECT_EQ(e.frames().back().text, "AddQualifiers: Incorrect source parameter type (USER MFCC)");
  e = fails(MFCC | HASENERGY, true, MFCC, MFCC);
  EXPECT_EQ(e.frames().back().text,
            "AddQualifiers: Incorrect qualifiers in parameter type (MFCC MFCC_E)");
  e = fails(MFCC | HASZEROM, true, MFCC, MFCC | HASZEROM);
  EXPECT_EQ(e.code(), 6371);
  e = fails(MFCC, false, MFCC, MFCC | HASDELTA);
  EXPECT_EQ(e.code(), 999);
  EXPECT_EQ(e.frames().back().text, "Incorrect qualifiers in parameter type (MFCC_D MFCC)");
}

TEST(FeatureXForm, TooFewColumnsAreRefused) {
  FeatureXForm x = swap_and_sum(USER, false);
  const HtkError e = expect_htk_error(
      [&] { convert_observations(user({{1, 2, 3}}), USER, Config{}, "f", &x); });
  EXPECT_EQ(e.code(), 999);
  EXPECT_EQ(e.frames().back().text, "ApplyStaticMat: Incorrect number of elements (3 2)");
}
