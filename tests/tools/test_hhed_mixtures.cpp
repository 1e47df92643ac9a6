// HHEd's mixture, variance-floor, regression-tree and duplication commands
// (JO+TI of pdfs, MD, PS, FA, FV, RC, RP, DP, MT, PR) against HTK 3.4.1 on
// HTKDemo's models (tests/golden/hhed, commands.txt): for each case HTK's
// exit code, its whole output (traces, warnings and errors) and every file
// it wrote, byte for byte, and no file more.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/testing.h"

using namespace ghtk::test;
namespace fs = std::filesystem;

namespace {

std::string hhed_golden(const std::string& rel) { return source("tests/golden/hhed/" + rel); }

// The HHEd arguments HTK was run with for `name` (commands.txt).
std::string args_of(const std::string& name) {
  std::istringstream in(slurp(hhed_golden("commands.txt")));
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, name.size() + 1, name + "|") == 0) return line.substr(name.size() + 1);
  ADD_FAILURE() << "no case " << name;
  return "";
}

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

class HHEdAsHtk : public ::testing::TestWithParam<const char*> {};

TEST_P(HHEdAsHtk, SameOutputFilesAndExitCode) {
  const std::string name = GetParam();
  const std::string out = "htk/" + std::string(name.compare(0, 4, "err_") == 0 ? "err" : name);
  TempDir d;
  run("ln -s " + source("tests/golden/context/in") + " in && ln -s " + hhed_golden("in") +
          " hin && mkdir -p " + out,
      d.path());
  const RunResult r = run(tool("HHEd") + " " + args_of(name) + " 2>&1", d.path());
  const std::string status = slurp(hhed_golden("htk/" + name + "/status"));
  EXPECT_EQ(name + " " + std::to_string(r.status) + "\n", status);
  EXPECT_EQ(r.out, slurp(hhed_golden("htk/" + name + "/log")));
  std::set<std::string> expected = files_in(hhed_golden(out));
  expected.erase("log");
  expected.erase("status");
  EXPECT_EQ(files_in(d / out), expected);
  for (const std::string& f : expected)
    EXPECT_EQ(slurp(d / (out + "/" + f)), slurp(hhed_golden(out + "/" + f))) << f;
}

INSTANTIATE_TEST_SUITE_P(
    Golden, HHEdAsHtk,
    ::testing::Values("rc", "rc_ns", "rc_one", "rc_trace", "rc_streams", "rc_mu", "rc_md", "md", "md_merges", "jo", "fa", "fa_mmf",
                      "fa_noapply", "fa_mix", "fv", "ps", "ps_big", "rp", "dp_s", "dp_m", "dp_plus", "mt", "err_rc_nostats",
                      "err_rp_novfloor", "err_pr", "err_dp_t", "err_fa_nostats", "err_ps_nostats",
                      "err_ti_nojo", "err_fv_nofile", "err_fv_badstream", "err_mt_missing",
                      "err_jo_floor", "err_md_zero", "err_rc_big", "err_ps_range", "err_fv_width",
                      "err_fv_mean"),
    [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

}  // namespace
