// HCopy, HList and HCompV on waveforms against HTK 3.4.1
// (tests/golden/frontend): every coded file, listing and model byte for
// byte, every error's exit status and HTK error chain, HTKDemo's tr7.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "tests/support/testing.h"

using namespace ghtk::test;
namespace fs = std::filesystem;

namespace {

std::string frontend(const std::string& rel) { return source("tests/golden/frontend/" + rel); }

// A work directory laid out as the golden one was when HTK ran: the inputs
// and configurations linked, the script files copied, out/ empty.
void make_workdir(const TempDir& d) {
  for (const char* link : {"in", "cfg", "htkdemo"})
    fs::create_directory_symlink(frontend(link), d / link);
  for (const char* scp : {"codetr.scp", "train.scp"}) fs::copy_file(frontend(scp), d / scp);
  fs::create_directories(d / "out/hcompv");
}

// "HCopy -C ..." -> our tool's path and the same arguments.
std::string ours(const std::string& line) {
  const size_t sp = line.find(' ');
  return tool(line.substr(0, sp)) + line.substr(sp);
}

std::vector<std::string> lines_of(const std::string& path) {
  std::istringstream in(slurp(path));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

std::string error_codes(const std::string& err) {
  std::string codes;
  const std::regex code(R"(ERROR \[\+(\d+)\])");
  for (std::sregex_iterator it(err.begin(), err.end(), code), end; it != end; ++it)
    codes += (codes.empty() ? "" : " ") + (*it)[1].str();
  return codes;
}

}  // namespace

TEST(WaveGolden, EveryOutputByteIdentical) {
  TempDir d;
  make_workdir(d);
  for (const std::string& line : lines_of(frontend("commands.txt"))) {
    const RunResult r = run(ours(line), d.path());
    EXPECT_EQ(r.status, 0) << line << "\n" << r.err;
  }
  int compared = 0;
  for (const auto& f : fs::recursive_directory_iterator(frontend("out"))) {
    if (!f.is_regular_file()) continue;
    const std::string rel = fs::relative(f.path(), frontend("out")).string();
    EXPECT_EQ(slurp(d / ("out/" + rel)), slurp(f.path().string())) << rel;
    ++compared;
  }
  EXPECT_EQ(compared, 57);
}

TEST(WaveGolden, ErrorsExitAsHtkWithItsErrorChain) {
  TempDir d;
  make_workdir(d);
  int n = 0;
  for (const std::string& line : lines_of(frontend("errors.txt"))) {
    const size_t arrow = line.find(" => ");
    const std::string cmd = line.substr(0, arrow);
    const RunResult r = run(ours(cmd), d.path());
    EXPECT_EQ("exit " + std::to_string(r.status) + " codes " + error_codes(r.err),
              line.substr(arrow + 4))
        << cmd << "\n" << r.err;
    EXPECT_FALSE(fs::exists(d / "out.mfc") || fs::exists(d / "out.wav")) << cmd;
    ++n;
  }
  EXPECT_EQ(n, 22);
}

TEST(WaveGolden, ErrorsNameTheFile) {
  TempDir d;
  make_workdir(d);
  const RunResult r = run(tool("HCopy") + " -C cfg/mfcc_0_d_a.cfg in/truncated.wav out.mfc", d.path());
  EXPECT_NE(r.err.find("in/truncated.wav"), std::string::npos) << r.err;
  const RunResult s = run(tool("HCopy") + " -C cfg/mfcc_0_d_a.cfg in/speech8k.sph out.mfc", d.path());
  EXPECT_NE(s.err.find("in/speech8k.sph is not in RIFF format"), std::string::npos) << s.err;
}

TEST(WaveGolden, PlpOnMagnitudesWarnsAsHtkDoesForEachFile) {
  TempDir d;
  make_workdir(d);
  spit(d / "plp.cfg", "SOURCEFORMAT = WAV\nTARGETKIND = PLP\nTARGETRATE = 100000\n");
  const RunResult r = run(tool("HCopy") + " -C plp.cfg in/speech8k.wav a.plp in/speech16k.wav b.plp",
                          d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string warning =
      " WARNING [-6371]  ValidCodeParms: Using linear spectrum with PLP in HCopy\n";
  EXPECT_EQ(r.out, warning + warning);
}

// HTKDemo's own data: HTK 3.4.1 codes tidata/tr7.adc with toolconfs/
// hcopy.conf into data/train/tr7.mfc, byte for byte, and so do we. With
// GHTK_HTKDEMO naming an HTKDemo folder, all ten of its files are checked.
TEST(WaveGolden, HtkDemoByteForByte) {
  TempDir d;
  RunResult r = run(tool("HCopy") + " -C " + frontend("htkdemo/hcopy.conf") + " " +
                    frontend("htkdemo/tr7.adc") + " tr7.mfc", d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "tr7.mfc"), slurp(frontend("htkdemo/tr7.mfc")));
  const char* demo = std::getenv("GHTK_HTKDEMO");
  if (!demo) return;
  int n = 0;
  for (const auto& f : fs::directory_iterator(std::string(demo) + "/tidata")) {
    if (f.path().extension() != ".adc") continue;
    const std::string stem = f.path().stem().string();
    const std::string dir = stem[1] == 'r' ? "train" : "test";
    r = run(tool("HCopy") + " -C " + demo + "/toolconfs/hcopy.conf " + f.path().string() + " " +
                stem + ".mfc", d.path());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(d / (stem + ".mfc")), slurp(std::string(demo) + "/data/" + dir + "/" + stem + ".mfc"))
        << stem;
    ++n;
  }
  EXPECT_EQ(n, 10);
}

// -N n (GraspHTK): the groups after the first are coded on N threads; the
// files, the trace and the MLF are the same for any N, and a failing group
// stops the run with the groups before it written and none after.
TEST(WaveThreads, SameOutputForAnyThreadCount) {
  TempDir d;
  make_workdir(d);
  std::string groups, mlf = "#!MLF!#\n";
  for (int k = 0; k < 6; ++k)
    for (const char* f : {"speech16k", "tonenoise16k", "speech8k"}) {
      const std::string out = std::string(f) + "_" + std::to_string(k);
      groups += std::string(" in/") + f + ".wav o/" + out + ".mfc";
      mlf += std::string("\"*/") + f + ".lab\"\n0 1000000 a\n1000000 2000000 b\n.\n";
    }
  spit(d / "in.mlf", mlf);
  std::string first;
  for (int threads : {1, 2, 3}) {
    run("rm -rf o && mkdir o", d.path());
    const RunResult r = run(tool("HCopy") + " -N " + std::to_string(threads) +
                                " -T 3 -C cfg/mfcc_0_d_a.cfg -I in.mlf -i o/out.mlf" + groups,
                            d.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string all = r.out + run("cat o/*", d.path()).out;
    if (threads == 1) first = all;
    EXPECT_TRUE(all == first) << threads << " threads";
  }
  EXPECT_NE(first.find("Source file format: WAV [WAVEFORM]"), std::string::npos);
  EXPECT_EQ(slurp(d / "o/speech8k_0.mfc"), slurp(frontend("out/mfcc_0_d_a_8k.mfc")));

  run("rm -rf o && mkdir o", d.path());
  const RunResult bad = run(tool("HCopy") + " -N 2 -C cfg/mfcc_0_d_a.cfg in/speech8k.wav o/a.mfc "
                                "in/truncated.wav o/b.mfc in/speech16k.wav o/c.mfc",
                            d.path());
  EXPECT_EQ(bad.status, 26) << bad.err;
  EXPECT_TRUE(fs::exists(d / "o/a.mfc"));
  EXPECT_FALSE(fs::exists(d / "o/b.mfc") || fs::exists(d / "o/c.mfc"));
  EXPECT_EQ(run(tool("HCopy") + " -N 0 in/speech8k.wav o/x.wav", d.path()).status, 5022 % 256);
}
