// HVite with context-dependent models against HTK 3.4.1: a small triphone
// system (tests/golden/cxnet/README.md) with word-internal and cross-word
// HMM lists, the HNET context settings, recognition, -m/-o model output,
// forced alignment, N-best lists and lattices, and HTK's errors when the
// network cannot be expanded. tests/golden/cxnet/commands.txt lists each
// run (name|HVite arguments); what HTK wrote is in out/, its stdout in
// out/NAME.log (-T 1), its stderr in out/NAME.err and its exit status in
// out/status.txt. The same arguments with our HVite must give the same
// bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "htkio/base/strings.h"
#include "tests/support/testing.h"

using namespace ghtk::test;

namespace {

std::string dir() { return source("tests/golden/cxnet"); }

struct HtkRun {
  std::string name, args;
};
// gtest names a parameter by this (not by its bytes).
void PrintTo(const HtkRun& r, std::ostream* os) { *os << r.name; }

std::vector<HtkRun> runs() {
  std::ifstream in(dir() + "/commands.txt");
  std::vector<HtkRun> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t bar = line.find('|');
    out.push_back({line.substr(0, bar), line.substr(bar + 1)});
  }
  return out;
}

// HTK's exit status of a run (out/status.txt: "NAME rc=N").
int htk_status(const std::string& name) {
  std::istringstream in(slurp(dir() + "/out/status.txt"));
  for (std::string n, rc; in >> n >> rc;)
    if (n == name) return std::stoi(rc.substr(3));
  return -1;
}

// The files a run writes: its -i MLF and its -z lattices.
std::vector<std::string> outputs(const HtkRun& r) {
  std::vector<std::string> files;
  const std::vector<std::string> a = ghtk::split_ws(r.args);
  std::string lat_dir;
  bool lattices = false;
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] == "-i") files.push_back(a[i + 1]);
    if (a[i] == "-l") lat_dir = a[i + 1];
    if (a[i] == "-z") lattices = true;
  }
  if (lattices)
    for (const char* u : {"s45", "s47"}) files.push_back(lat_dir + "/" + u + ".lat");
  return files;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

class HViteContext : public ::testing::TestWithParam<HtkRun> {};

}  // namespace

TEST_P(HViteContext, AsHtk) {
  const HtkRun& r = GetParam();
  TempDir tmp;
  run("ln -s " + dir() + "/in/* . && mkdir -p out/xw out/wi out/xwflm", tmp.path());
  const RunResult got = run(tool("HVite") + " " + r.args, tmp.path());
  const int want = htk_status(r.name);
  ASSERT_EQ(got.status, want) << got.err;
  if (want != 0) {
    // HTK's error line (its FATAL line names the program's path).
    EXPECT_EQ(first_line(got.err), first_line(slurp(dir() + "/out/" + r.name + ".err")));
    return;
  }
  for (const std::string& f : outputs(r)) {
    EXPECT_EQ(slurp(tmp / f), slurp(dir() + "/" + f)) << f;
  }
  if (r.args.find("-T 1") != std::string::npos) {
    EXPECT_EQ(got.out, slurp(dir() + "/out/" + r.name + ".log"));
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, HViteContext, ::testing::ValuesIn(runs()),
                         [](const ::testing::TestParamInfo<HtkRun>& i) { return i.param.name; });
