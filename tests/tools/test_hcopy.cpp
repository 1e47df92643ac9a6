// HCopy against HTK 3.4.1's outputs (formats/hcopy) and its other modes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "htkio/parm/parm.h"
#include "tests/support/testing.h"

using namespace ghtk;
using ghtk::test::golden;
using ghtk::test::run;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;
using ghtk::test::tool;

namespace {

std::string corpus(const std::string& n) { return golden("corpus/data/" + n + ".usr"); }

Observations load(const std::string& path) {
  Config c;
  return read_observations(path, c);
}

bool exists(const std::string& p) { return std::ifstream(p).good(); }

}  // namespace

TEST(HCopyGolden, EveryOutputByteIdentical) {
  TempDir d;
  run("ln -s " + golden("corpus") + " corpus && mkdir hcopy", d.path());
  std::istringstream cmds(slurp(golden("formats/commands.txt")));
  std::string line;
  int n = 0;
  while (std::getline(cmds, line)) {
    if (line.rfind("HCopy ", 0) != 0) continue;
    // "HCopy -A -C hcopy/X.cfg src tgt": configs from the golden dir.
    std::string args = line.substr(5);
    args.replace(args.find("-C hcopy/"), 9, "-C " + golden("formats/hcopy/"));
    auto r = run(tool("HCopy") + args, d.path());
    EXPECT_EQ(r.status, 0) << line << r.err;
    std::string tgt = line.substr(line.rfind(' ') + 1);
    EXPECT_EQ(slurp(d / tgt), slurp(golden("formats/" + tgt))) << line;
    ++n;
  }
  EXPECT_EQ(n, 12);
}

TEST(HCopy, SegmentsAndConcatenation) {
  TempDir d;
  spit(d / "plain.cfg", "SAVEWITHCRC = F\n");
  const std::string a = corpus("u1_train_005"), b = corpus("u2_train_006");
  Observations oa = load(a), ob = load(b);
  // -s/-e in 100 ns: frames [st/period, en/period).
  auto r = run(tool("HCopy") + " -C plain.cfg -s 300000 -e 1000000 " + a + " seg.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  Observations seg = load(d / "seg.usr");
  EXPECT_TRUE(seg.data == oa.data.middleRows(3, 7));
  // Negative end: relative to the end of the file.
  r = run(tool("HCopy") + " -C plain.cfg -e -500000 " + a + " neg.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(load(d / "neg.usr").frames(), oa.frames() - 5);
  // Concatenation, and a second group on the same command line; default CRC.
  r = run(tool("HCopy") + " " + a + " + " + b + " cat.usr " + b + " two.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  Observations cat = load(d / "cat.usr");
  ASSERT_EQ(cat.frames(), oa.frames() + ob.frames());
  EXPECT_TRUE(cat.data.topRows(oa.frames()) == oa.data);
  EXPECT_TRUE(cat.data.bottomRows(ob.frames()) == ob.data);
  EXPECT_EQ(slurp(d / "two.usr"), slurp(golden("formats/hcopy/u2_train_006.crc.usr")));
  // Deltas are computed per source file, then joined.
  spit(d / "da.cfg", "TARGETKIND = USER_D_A\nSAVEWITHCRC = F\n");
  r = run(tool("HCopy") + " -C da.cfg " + a + " + " + b + " catda.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  Observations catda = load(d / "catda.usr");
  EXPECT_TRUE(catda.data.bottomRows(ob.frames()) == load(golden("formats/hcopy/u2_train_006.da.usr")).data);
}

TEST(HCopy, ScriptPairsAndByteOrder) {
  TempDir d;
  spit(d / "pairs.scp", corpus("u1_train_005") + " n1.usr\n" + corpus("u2_train_006") + " n2.usr\n");
  spit(d / "nat.cfg", "NATURALWRITEORDER = T\nSAVEWITHCRC = F\n");
  auto r = run(tool("HCopy") + " -C nat.cfg -S pairs.scp", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "n1.usr"), slurp(golden("formats/hcopy/u1_train_005.natural.usr")));
  EXPECT_EQ(slurp(d / "n2.usr"), slurp(golden("formats/hcopy/u2_train_006.natural.usr")));
  // Natural order back to big-endian with CRC and compression.
  spit(d / "back.cfg", "NATURALREADORDER = T\nSAVECOMPRESSED = T\n");
  r = run(tool("HCopy") + " -C back.cfg n1.usr cc.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "cc.usr"), slurp(golden("formats/hcopy/u1_train_005.compcrc.usr")));
}

TEST(HCopy, CsvImport) {
  TempDir d;
  std::string csv = "t0,t1,p0,p1,p2\n";
  for (int i = 0; i < 6; ++i)
    csv += std::to_string(i) + "," + std::to_string(i * 2) + ",0." + std::to_string(i) +
           ",0.9,0.0" + std::to_string(i) + "\n";
  spit(d / "cap.csv", csv);
  spit(d / "csv.cfg", "SOURCEFORMAT = CSV\nCSVCOLUMNS = \"0-1 2-4 max(2-4)\"\nSOURCERATE = 100000\n");
  auto r = run(tool("HCopy") + " -C csv.cfg cap.csv cap.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  std::string bytes = slurp(d / "cap.usr");
  // USER_K header: 6 frames, 100000, 6 floats, kind 9 | 010000 = 0x1009.
  EXPECT_EQ(bytes.substr(0, 12), std::string("\0\0\0\x06\0\x01\x86\xa0\0\x18\x10\x09", 12));
  Observations o = load(d / "cap.usr");
  ASSERT_EQ(o.dim(), 6);
  EXPECT_FLOAT_EQ(o.data(3, 1), 6.0f);
  EXPECT_FLOAT_EQ(o.data(3, 5), 0.9f);
  // Malformed capture: error naming the line, no output.
  spit(d / "bad.csv", "1,2,3,4,5\n1,2,3\n");
  r = run(tool("HCopy") + " -C csv.cfg bad.csv bad.usr", d.path());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("line 2 of File bad.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(d / "bad.usr"));
}

TEST(HCopy, ErrorsExitNonzeroAndLeaveNoOutput) {
  TempDir d;
  write_damaged_parm_files(d);
  spit(d / "n.cfg", "TARGETKIND = USER_D_N\n");
  spit(d / "bad.cfg", "TARGETKIND = USER_X\n");
  spit(d / "user.cfg", "TARGETKIND = USER\n");  // no IsWave check: the buffer opens the file
  const std::string ok = corpus("u1_train_005");
  struct Case {
    std::string args, code;
  } cases[] = {
      {"trunc.usr", "+6313"},          {"short.usr", "+6313"},
      {"crc.usr", "+6350"},            {"kind.usr", "+6313"},
      {"-C user.cfg missing.usr", "+6310"}, {"'" + ok + "[5'", "+5024"},
      {"missing.usr", "+1011"},        {"trunc.usr", "+1013"},
      {"-C n.cfg " + ok, "+1019"},     {"-C bad.cfg " + ok, "+6370"},
      {"-s 50000000 " + ok, "+1030"},  {"-s 500000 -e 500000 " + ok, "+1030"},
      {ok + " + short.usr", "+6313"},  {"-O NIST " + ok, "+6270"},
  };
  for (const auto& c : cases) {
    auto r = run(tool("HCopy") + " " + c.args + " out.usr", d.path());
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.err.find("ERROR [" + c.code + "]"), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("FATAL ERROR - Terminating program HCopy"), std::string::npos);
    EXPECT_FALSE(exists(d / "out.usr")) << c.args;
  }
  // A lone argument and a dangling "+".
  EXPECT_NE(run(tool("HCopy") + " " + ok, d.path()).status, 0);
  EXPECT_NE(run(tool("HCopy") + " " + ok + " +", d.path()).status, 0);
  // Inconsistent concatenation: different sample periods.
  spit(d / "p.cfg", "SOURCEFORMAT = CSV\nSOURCERATE = 200000\n");
  spit(d / "x.csv", "1\n2\n");
  run(tool("HCopy") + " -C p.cfg x.csv x.usr", d.path());
  auto r = run(tool("HCopy") + " " + ok + " + x.usr out.usr", d.path());
  EXPECT_NE(r.err.find("ERROR [+1032]"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(d / "out.usr"));
}

TEST(HCopy, LabelsFollowSegmentsAndConcatenation) {
  // Expected texts are what HTK 3.4.1's HCopy wrote for the same commands.
  TempDir d;
  std::string five = slurp(golden("corpus/data/u1_train_005.usr"));
  // A 7-frame USER file: header with 7 samples, first 7 frames of the corpus file.
  std::string hdr = five.substr(0, 12);
  hdr[0] = hdr[1] = hdr[2] = 0;
  hdr[3] = 7;
  spit(d / "a.usr", hdr + five.substr(12, 7 * 132));
  spit(d / "b.usr", hdr + five.substr(12 + 132, 7 * 132));
  spit(d / "a.lab", "0 200000 a w1\n200000 500000 b\n500000 700000 a w2\n");
  spit(d / "b.lab", "0 100000 c\n100000 700000 d\n");
  run("mkdir outl", d.path());
  auto r = run(tool("HCopy") + " -x b -m 100000 -l outl a.usr o.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "outl/o.lab"), "a w1\n100000 400000 b\n400000 600000 a w2\n");
  EXPECT_EQ(load(d / "o.usr").frames(), 5);  // 0.2-0.1 s to 0.5+0.1 s
  r = run(tool("HCopy") + " -i out.mlf a.usr + b.usr o.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "out.mlf"),
            "#!MLF!#\n\"o.lab\"\n0 200000 a w1\n200000 500000 b\n500000 700000 a w2\n"
            "700000 800000 c\n800000 1400000 d\n.\n");
  r = run(tool("HCopy") + " -a 2 -n 2 2 -l outl a.usr o2.usr", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "outl/o2.lab"), "0 200000 a w2\n");
  // HTK requires both indices of -n: a lone index is an error.
  r = run(tool("HCopy") + " -n 2 -l outl a.usr o3.usr", d.path());
  EXPECT_NE(r.err.find("ERROR [+1030]  FixLabIdxs"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(d / "o3.usr"));
  r = run(tool("HCopy") + " -x q -l outl a.usr o3.usr", d.path());
  EXPECT_NE(r.err.find("ERROR [+6571]"), std::string::npos) << r.err;
  r = run(tool("HCopy") + " -L nodir a.usr o3.usr", d.path());
  EXPECT_NE(r.err.find("ERROR [+6510]"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(d / "o3.usr"));
}

TEST(HCopy, DemoRecipeRuns) {
  const std::string bin = ghtk::test::tool_dir();
  for (const char* golden_dir : {"", "GHTK_GOLDEN=/nonexistent "}) {
    auto r = run(std::string(golden_dir) + "GHTK_BIN=" + bin + " " +
                 ghtk::test::source("recipes/demo.sh"));
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Sample Kind:   USER_D_A_K"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("identical to the source"), std::string::npos) << r.out;
  }
}
