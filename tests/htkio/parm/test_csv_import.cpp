// CSV/text glove captures imported as USER frames (SOURCEFORMAT = CSV).
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/parm/csv_import.h"
#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;
using ghtk::test::spit;
using ghtk::test::TempDir;

namespace {

Config csv_config(const std::string& extra = "") {
  Config c;
  c.load_text("SOURCEFORMAT = CSV\n" + extra, "cfg");
  return c;
}

Observations import(const std::string& text, const std::string& extra = "",
                    const std::string& suffix = "") {
  TempDir d;
  spit(d / "cap.csv", text);
  return read_observations(d / "cap.csv" + suffix, csv_config(extra));
}

HtkError import_error(const std::string& text, const std::string& extra = "") {
  return expect_htk_error([&] { import(text, extra); });
}

}  // namespace

TEST(CsvColumns, RangesSinglesAndMax) {
  auto f = parse_csv_columns("0-2 5 max(3-4)");
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].columns, std::vector<int>{0});
  EXPECT_EQ(f[3].columns, std::vector<int>{5});
  EXPECT_TRUE(f[4].is_max);
  EXPECT_EQ(f[4].columns, (std::vector<int>{3, 4}));
  EXPECT_EQ(parse_csv_columns("0-15 16-31 max(16-31)").size(), 33u);
  EXPECT_EQ(parse_csv_columns("0-31").size(), 32u);
  EXPECT_EQ(parse_csv_columns("0-15").size(), 16u);
  EXPECT_EQ(parse_csv_columns("max(1, 3-4)")[0].columns, (std::vector<int>{1, 3, 4}));
  for (const char* bad : {"", "3-1", "a", "max(1", "max()", "-2", "1-"})
    EXPECT_EQ(expect_htk_error([&] { parse_csv_columns(bad); }).code(), 6313) << bad;
}

TEST(CsvImport, HeaderSeparatorsAndFeatures) {
  const std::string body = "1,2,3,4\n5,6,7,8.5\n";
  Observations o = import("a,b,c,d\n" + body, "CSVCOLUMNS = \"0 max(1-3) 2-3\"\n");
  EXPECT_EQ(o.kind, USER);
  EXPECT_EQ(o.sample_period, 100000);
  ASSERT_EQ(o.frames(), 2);
  ASSERT_EQ(o.dim(), 4);
  EXPECT_FLOAT_EQ(o.data(0, 1), 4.0f);
  EXPECT_FLOAT_EQ(o.data(1, 1), 8.5f);
  EXPECT_FLOAT_EQ(o.data(1, 2), 7.0f);
  // Numeric first line is data unless CSVHEADER = T; other separators.
  EXPECT_EQ(import(body).frames(), 2);
  EXPECT_EQ(import(body, "CSVHEADER = T\n").frames(), 1);
  Observations semi = import("1;2\r\n\r\n3;4\r\n", "SOURCERATE = 200000\n");
  EXPECT_EQ(semi.frames(), 2);
  EXPECT_EQ(semi.sample_period, 200000);
  EXPECT_FLOAT_EQ(semi.data(1, 1), 4.0f);
  EXPECT_EQ(import("1\t2\n3\t4\n").dim(), 2);
  EXPECT_EQ(import("1 2  3\n4 5 6\n").dim(), 3);
  // Segments of the imported frames.
  Observations seg = import("1\n2\n3\n4\n", "", "[1,2]");
  ASSERT_EQ(seg.frames(), 2);
  EXPECT_FLOAT_EQ(seg.data(0, 0), 2.0f);
  // Conversion applies as for any source.
  Observations d = import("1\n2\n3\n4\n", "TARGETKIND = USER_D_A\n");
  EXPECT_EQ(d.dim(), 3);
  EXPECT_EQ(d.kind, USER | HASDELTA | HASACCS);
}

TEST(CsvImport, MalformedRowsNameFileAndLine) {
  HtkError e = import_error("1,2\n3,4\n5\n");
  EXPECT_EQ(e.code(), 6313);
  EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("cap.csv"), std::string::npos);
  HtkError n = import_error("1,2\n3,x\n");
  EXPECT_NE(std::string(n.what()).find("line 2 column 1"), std::string::npos) << n.what();
  EXPECT_NE(std::string(import_error("h1,h2\n", "").what()).find("no data"), std::string::npos);
  EXPECT_NE(std::string(import_error("1,2\n", "CSVCOLUMNS = \"0-2\"\n").what()).find("column 2"),
            std::string::npos);
  EXPECT_EQ(import_error("1\n", "SOURCERATE = 0\n").code(), 6313);
  EXPECT_EQ(import_error("1\nnan\n").code(), 6313);
  Config c = csv_config();
  EXPECT_EQ(expect_htk_error([&] { read_observations("/nonexistent.csv", c); }).code(), 6310);
}
