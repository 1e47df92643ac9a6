// Every malformed-input path of the parameter file reader: HtkError with
// HTK's code, naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "htkio/base/byte_order.h"
#include "htkio/base/error.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::expect_htk_error;
using ghtk::test::golden;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;

namespace {

std::string header(int32_t n, int32_t period, int16_t size, uint16_t kind) {
  std::string h(12, '\0');
  auto* p = reinterpret_cast<unsigned char*>(&h[0]);
  bytes::put32(p, uint32_t(n), true);
  bytes::put32(p + 4, uint32_t(period), true);
  bytes::put16(p + 8, uint16_t(size), true);
  bytes::put16(p + 10, kind, true);
  return h;
}

// Reads `content` from a file named name and returns the error.
HtkError read_error(const std::string& content, const std::string& name = "bad.usr",
                    const std::string& suffix = "") {
  TempDir d;
  spit(d / name, content);
  Config cfg;
  return expect_htk_error([&] { read_observations(d / name + suffix, cfg); });
}

const std::string& source() {
  static const std::string s = slurp(golden("corpus/data/u1_train_005.usr"));
  return s;
}

void expect_names(const HtkError& e, int code, const std::string& what) {
  EXPECT_EQ(e.code(), code) << e.what();
  EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
}

}  // namespace

TEST(ParmErrors, TruncatedHeader) {
  expect_names(read_error(source().substr(0, 10)), 6313, "bad.usr");
  expect_names(read_error(""), 6313, "cannot read HTK Header");
}

TEST(ParmErrors, ImpossibleHeaderValues) {
  expect_names(read_error(header(0, 100000, 132, USER)), 6313, "nSamples=0");
  expect_names(read_error(header(1, 0, 4, USER) + std::string(4, '\0')), 6313, "bad.usr");
  expect_names(read_error(header(1, 100000, 0, USER)), 6313, "bad.usr");
  expect_names(read_error(header(1, 100000, 7, USER) + std::string(7, '\0')), 6313,
               "not a multiple of 4");
  expect_names(read_error(header(1, 100000, 4, WAVEFORM) + std::string(4, '\0')), 6313,
               "not a multiple of 2");
}

TEST(ParmErrors, SampleCountDoesNotMatchFileSize) {
  expect_names(read_error(source().substr(0, 1000)), 6313, "has 1000 bytes");
  expect_names(read_error(source() + "xx"), 6313, "198 samples of 132 bytes");
  // A _K file whose checksum is missing.
  std::string crc = slurp(golden("formats/hcopy/u1_train_005.crc.usr"));
  expect_names(read_error(crc.substr(0, crc.size() - 2)), 6313, "+ CRC");
}

TEST(ParmErrors, UnknownKind) {
  std::string s = source();
  s[10] = 0;
  s[11] = 13;  // base kind 13 does not exist
  expect_names(read_error(s), 6313, "unknown parameter kind 13");
}

TEST(ParmErrors, BadCrc) {
  std::string crc = slurp(golden("formats/hcopy/u1_train_005.crc.usr"));
  crc[100] ^= 1;
  expect_names(read_error(crc), 6350, "bad.usr");
  std::string cc = slurp(golden("formats/hcopy/u1_train_005.compcrc.usr"));
  cc[20] ^= 4;  // inside the A vector
  expect_names(read_error(cc), 6350, "Crc error");
}

TEST(ParmErrors, CompressedWithoutScaleVectors) {
  expect_names(read_error(header(3, 100000, 66, USER | HASCOMPX) + std::string(198, '\0')),
               6313, "COMPX");
}

TEST(ParmErrors, UnreadableFile) {
  Config cfg;
  expect_names(expect_htk_error([&] { read_observations("/nonexistent/x.usr", cfg); }), 6310,
               "/nonexistent/x.usr");
  TempDir d;
  expect_names(expect_htk_error([&] { read_observations(d.path(), cfg); }), 6310,
               "cannot read Parm File");
}

TEST(ParmErrors, BadExtendedNames) {
  expect_names(expect_htk_error([] { parse_extname("a.usr[3"); }), 5024, "comma missing");
  expect_names(expect_htk_error([] { parse_extname("a.usr[3,4"); }), 5024, "] missing");
  expect_names(expect_htk_error([] { parse_extname("a.usr[x,4]"); }), 5024, "bad index");
  expect_names(expect_htk_error([] { parse_extname("a=[1,2]"); }), 5024, "no file name");
  expect_names(read_error(source(), "ok.usr", "[3,500]"), 6313, "not within file");
  expect_names(read_error(source(), "ok.usr", "[10,5]"), 6313, "not within file");
}

TEST(ParmErrors, SourceKindMismatch) {
  TempDir d;
  spit(d / "a.usr", source());
  Config cfg;
  cfg.load_text("SOURCEKIND = MFCC\n", "cfg");
  expect_names(expect_htk_error([&] { read_observations(d / "a.usr", cfg); }), 6320,
               "src file kind[USER] != IOConfig[MFCC]");
}

TEST(ParmErrors, ImpossibleConversion) {
  TempDir d;
  spit(d / "a.usr", source());
  Config cfg;
  cfg.load_text("TARGETKIND = USER_E_D\n", "cfg");
  expect_names(expect_htk_error([&] { read_observations(d / "a.usr", cfg); }), 6322,
               "cannot convert USER to USER_E_D");
  Config c2;
  c2.load_text("TARGETKIND = MFCC\n", "cfg");
  expect_names(expect_htk_error([&] { read_observations(d / "a.usr", c2); }), 6322, "a.usr");
  Config c3;
  c3.load_text("TARGETKIND = USER_D\nDELTAWINDOW = 0\n", "cfg");
  expect_names(expect_htk_error([&] { read_observations(d / "a.usr", c3); }), 6322,
               "DELTAWINDOW");
  Config c4;
  c4.load_text("SOURCEFORMAT = ESIG\n", "cfg");
  expect_names(expect_htk_error([&] { read_observations(d / "a.usr", c4); }), 6270, "ESIG");
}

TEST(ParmErrors, WriteFailures) {
  Observations empty;
  empty.kind = USER;
  empty.sample_period = 100000;
  empty.data.resize(0, 3);
  TempDir d;
  Config cfg;
  expect_names(expect_htk_error([&] { write_observations(d / "o.usr", empty, cfg); }), 6352,
               "o.usr");
  EXPECT_FALSE(std::ifstream(d / "o.usr").good());
  Observations big;
  big.kind = USER;
  big.sample_period = 100000;
  big.data.resize(1, 2);
  big.data << 1.0f, 2.0f;
  EXPECT_THROW(write_observations("/nonexistent/dir/o.usr", big, cfg), HtkError);
}
