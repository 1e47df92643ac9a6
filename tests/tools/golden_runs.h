// Golden tool runs described by a golden folder's commands.txt ("NAME:
// command | files", outputs in htk/NAME/ with the standard output as
// stdout) and errors.txt ("NAME: setup ;; command", HTK's exit status and
// standard error in htk/errors/NAME.err), each run in a fresh copy of the
// folder's in/.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "htkio/base/strings.h"
#include "tests/support/testing.h"

namespace ghtk::test {

struct GoldenRun {
  std::string name, setup, command;
  std::vector<std::string> files;
};

inline std::vector<GoldenRun> golden_runs(const std::string& folder, const std::string& list,
                                          const std::string& sep) {
  std::vector<GoldenRun> out;
  std::ifstream in(source("tests/golden/" + folder + "/" + list));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    GoldenRun r;
    const size_t colon = line.find(':'), bar = line.find(sep, colon);
    r.name = line.substr(0, colon);
    std::string a = std::string(trim(line.substr(colon + 1, bar - colon - 1)));
    std::string b = std::string(trim(line.substr(bar + sep.size())));
    if (sep == "|") {
      r.command = a;
      r.files = split_ws(b);
    } else {
      r.setup = a;
      r.command = b;
    }
    out.push_back(r);
  }
  return out;
}

// A fresh copy of tests/golden/<folder>/in.
inline void copy_inputs(const std::string& folder, const TempDir& d) {
  std::filesystem::copy(source("tests/golden/" + folder + "/in"), d.path(),
                        std::filesystem::copy_options::recursive);
}

// Every commands.txt run: the standard output and each file as HTK's.
inline void expect_golden_outputs(const std::string& folder) {
  const std::string htk = source("tests/golden/" + folder + "/htk/");
  for (const GoldenRun& g : golden_runs(folder, "commands.txt", "|")) {
    TempDir d;
    copy_inputs(folder, d);
    RunResult r = run(g.command, d.path());
    EXPECT_EQ(r.status, 0) << g.name << ": " << r.err;
    EXPECT_EQ(r.out, slurp(htk + g.name + "/stdout")) << g.name;
    for (const std::string& f : g.files)
      EXPECT_EQ(slurp(d / f), slurp(htk + g.name + "/" + f)) << g.name << ": " << f;
  }
}

// Every errors.txt run: HTK's exit status and error messages.
inline void expect_golden_errors(const std::string& folder) {
  const std::string htk = source("tests/golden/" + folder + "/htk/errors/");
  for (const GoldenRun& g : golden_runs(folder, "errors.txt", ";;")) {
    TempDir d;
    copy_inputs(folder, d);
    run(g.setup, d.path());
    RunResult r = run(g.command, d.path());
    const std::string want = slurp(htk + g.name + ".err");
    const size_t nl = want.find('\n');
    EXPECT_EQ(std::to_string(r.status), want.substr(0, nl)) << g.name << ": " << r.err;
    EXPECT_EQ(r.err, want.substr(nl + 1)) << g.name;
  }
}

}  // namespace ghtk::test
