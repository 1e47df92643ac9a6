// HList against HTK 3.4.1's listings (formats/hlist) and its error paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tests/support/testing.h"

using ghtk::test::golden;
using ghtk::test::run;
using ghtk::test::slurp;
using ghtk::test::spit;
using ghtk::test::TempDir;
using ghtk::test::tool;

namespace {

// A directory laid out as the golden commands expect (corpus/, hcopy/, hlist/).
struct GoldenDir {
  TempDir dir;
  GoldenDir() {
    run("ln -s " + golden("corpus") + " corpus && ln -s " + golden("formats/hcopy") +
            " hcopy && ln -s " + golden("formats/hlist") + " hlist",
        dir.path());
  }
};

// The golden listing each HList command of formats/commands.txt produced.
std::string listing_for(const std::string& cmd) {
  std::string file = cmd.substr(cmd.rfind(' ') + 1);
  std::string base = file.substr(file.rfind('/') + 1);
  base = base.substr(0, base.size() - 4);  // .usr
  if (cmd.find("corpus/data") != std::string::npos) return base + ".src.txt";
  if (cmd.find("-s ") != std::string::npos) return base + ".tail.txt";
  if (cmd.find("-t -z") != std::string::npos) return base + ".header.txt";
  return base + ".txt";
}

}  // namespace

TEST(HListGolden, EveryListingIdentical) {
  GoldenDir g;
  std::istringstream cmds(slurp(golden("formats/commands.txt")));
  std::string line;
  int n = 0;
  while (std::getline(cmds, line)) {
    if (line.rfind("HList ", 0) != 0) continue;
    auto r = run(tool("HList") + line.substr(5), g.dir.path());
    EXPECT_EQ(r.status, 0) << line << "\n" << r.err;
    EXPECT_EQ(r.out, slurp(golden("formats/hlist/" + listing_for(line)))) << line;
    ++n;
  }
  EXPECT_EQ(n, 22);
}

TEST(HList, StreamsStructureRawAndItems) {
  // Checked against HTK 3.4.1's HList on the same file and options.
  GoldenDir g;
  spit(g.dir / "da.cfg", "TARGETKIND = USER_D_A\n");
  auto r = run(tool("HList") + " -C da.cfg -n 3 -o -s 197 -i 10 corpus/data/u1_train_005.usr",
               g.dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("x.2:     Del-1   Del-2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x.3:     Acc-1   Acc-2"), std::string::npos);
  EXPECT_NE(r.out.find("----------------------------------- Samples: 197->-1 "
                       "-----------------------------------\n197.1:   0.428   0.259"),
            std::string::npos)
      << r.out;
  auto raw = run(tool("HList") + " -r -s 1 -e 1 corpus/data/u1_train_005.usr", g.dir.path());
  EXPECT_EQ(raw.out.substr(0, 26), "4.715250e-01 2.727639e-01 ");
  EXPECT_EQ(std::count(raw.out.begin(), raw.out.end(), '\n'), 1);
  auto narrow = run(tool("HList") + " -h -i 4 -e 0 corpus/data/u1_train_005.usr", g.dir.path());
  EXPECT_NE(narrow.out.find("  Sample Bytes:  132    \n  Sample Kind:   USER\n"),
            std::string::npos)
      << narrow.out;
  EXPECT_NE(narrow.out.find("0:       0.465   0.290   0.174   0.252\n         0.339"),
            std::string::npos);
}

TEST(HList, ErrorsExitNonzeroWithMessage) {
  TempDir d;
  write_damaged_parm_files(d);
  spit(d / "n.cfg", "TARGETKIND = USER\n");  // no IsWave check: the buffer opens the file
  struct Case {
    std::string args, code, text;
  } cases[] = {
      {"trunc.usr", "+6313", "trunc.usr"},
      {"trunc.usr", "+1113", "IsWave: cannot read HTK Header in File trunc.usr"},
      {"missing.usr", "+1110", "IsWave: cannot open File missing.usr"},
      {"short.usr", "+6313", "has 500 bytes"},
      {"crc.usr", "+6350", "Crc error"},
      {"kind.usr", "+6313", "unknown parameter kind 20"},
      {"-C n.cfg missing.usr", "+6310", "missing.usr"},
      {"'short.usr[1'", "+5024", "comma missing"},
      {"-n 3 short.usr", "+6313", "short.usr"},
      {"-n 3 " + golden("corpus/data/u1_train_005.usr"), "+6372", "cant split USER into 3"},
      {"-i 0 x", "+5022", "-i"},
      {"-s 5 -e 2 x", "+5022", "-e"},
      {"-q x", "+1119", "Unknown switch"},
  };
  for (const auto& c : cases) {
    auto r = run(tool("HList") + " " + c.args, d.path());
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.err.find("ERROR [" + c.code + "]"), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.text), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("FATAL ERROR - Terminating program HList"), std::string::npos);
  }
}

TEST(HList, UsageOnNoArguments) {
  auto r = run(tool("HList"));
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("USAGE: HList [options] file ..."), std::string::npos);
  EXPECT_NE(r.out.find(" -z "), std::string::npos);
}

TEST(HList, EnergyStreamsAndSuppressionAsHtk) {
  // An MFCC_E file of 3 frames (3 cepstra + energy) listed as MFCC_E_N_D_A;
  // the expected text is HTK 3.4.1's HList output for the same file.
  TempDir d;
  std::string f = std::string("\0\0\0\x03\0\x01\x86\xa0\0\x10\0\x46", 12);
  for (int t = 0; t < 3; ++t)
    for (int j = 0; j < 4; ++j) {
      float v = (t + 1) * (j + 1) * 0.5f - j;
      unsigned char b[4];
      std::memcpy(b, &v, 4);
      f += std::string{char(b[3]), char(b[2]), char(b[1]), char(b[0])};
    }
  spit(d / "tiny.htk", f);
  spit(d / "en.cfg", "TARGETKIND = MFCC_E_N_D_A\n");
  auto r = run(tool("HList") + " -C en.cfg -n 2 -o -t -i 4 tiny.htk", d.path());
  EXPECT_EQ(r.out, R"(---------------- Target ----------------
  Sample Bytes:  44     
  Sample Kind:   MFCC_E_D_N_A
  Num Comps:     11     
  Sample Period: 10000.0 us
  Num Samples:   3      
  File Format:   HTK
-------- Observation Structure ---------
x.1:    MFCC-1  MFCC-2  MFCC-3   Del-1
         Del-2   Del-3   Acc-1   Acc-2
         Acc-3
x.2:      DelE    AccE
------------ Samples: 0->-1 ------------
0.1:     0.500   0.000  -0.500   0.250
         0.500   0.750   0.005   0.010
         0.015
0.2:     1.000   0.020
1.1:     1.000   1.000   1.000   0.300
         0.600   0.900   0.000   0.000
         0.000
1.2:     1.200   0.000
2.1:     1.500   2.000   2.500   0.250
         0.500   0.750  -0.005  -0.010
        -0.015
2.2:     1.000  -0.020
----------------- END ------------------
)");
  r = run(tool("HList") + " -C en.cfg -n 4 -o -e 0 tiny.htk", d.path());
  EXPECT_EQ(r.out, R"(-------------------------------- Observation Structure ---------------------------------
x.1:    MFCC-1  MFCC-2  MFCC-3
x.2:     Del-1   Del-2   Del-3
x.3:     Acc-1   Acc-2   Acc-3
x.4:      DelE    AccE
------------------------------------ Samples: 0->0 -------------------------------------
0.1:     0.500   0.000  -0.500
0.2:     0.250   0.500   0.750
0.3:     0.005   0.010   0.015
0.4:     1.000   0.020
----------------------------------------- END ------------------------------------------
)");
}
