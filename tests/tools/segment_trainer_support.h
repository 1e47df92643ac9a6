// Helpers for the HCompV / HInit / HRest tests: running the tools as the
// recipes do, and comparing HMM definition files with HTK's value by value.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/testing.h"

namespace ghtk::test {

// tests/golden/init/<rel>: the small corpus and HTK 3.4.1's outputs on it.
inline std::string init_data(const std::string& rel) { return source("tests/golden/init/" + rel); }

// The lines of a file of commands ("HInit -T 1 ...").
inline std::vector<std::string> command_lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// Runs "TOOL args..." with our build of TOOL in cwd.
inline RunResult run_line(const std::string& line, const std::string& cwd) {
  return run(tool(line.substr(0, line.find(' '))) + line.substr(line.find(' ')), cwd);
}

inline void copy_tree(const std::string& from, const std::string& to) {
  std::filesystem::copy(from, to, std::filesystem::copy_options::recursive |
                                      std::filesystem::copy_options::overwrite_existing);
}

// Same tokens; numbers within rel (or abs, near zero). The first
// difference is reported with its position.
inline void expect_same_hmm_text(const std::string& ours, const std::string& htk,
                                 const std::string& what, double rel = 1e-6,
                                 double abs = 1e-9) {
  std::istringstream a(ours), b(htk);
  std::string x, y;
  int n = 0;
  while (true) {
    const bool ga = bool(a >> x), gb = bool(b >> y);
    ASSERT_EQ(ga, gb) << what << ": token counts differ after token " << n;
    if (!ga) break;
    ++n;
    char* ea = nullptr;
    char* eb = nullptr;
    const double dx = std::strtod(x.c_str(), &ea), dy = std::strtod(y.c_str(), &eb);
    if (*ea == '\0' && *eb == '\0' && ea != x.c_str() && eb != y.c_str()) {
      ASSERT_LE(std::fabs(dx - dy), std::max(abs, rel * std::fabs(dy)))
          << what << ": token " << n << " is " << x << ", HTK wrote " << y;
    } else {
      ASSERT_EQ(x, y) << what << ": token " << n;
    }
  }
}

// Compares each file (relative path) of ours_dir with htk_dir.
inline void expect_same_files(const std::string& ours_dir, const std::string& htk_dir,
                              const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    ASSERT_TRUE(std::filesystem::exists(ours_dir + "/" + f)) << f << " not written";
    expect_same_hmm_text(slurp(ours_dir + "/" + f), slurp(htk_dir + "/" + f), f);
  }
}

// A directory laid out as the golden recipe's working directory: config,
// scripts and prototypes copied, corpus/ a link to the golden corpus.
inline void make_golden_workdir(const std::string& dir) {
  for (const char* f : {"config", "train.scp"})
    std::filesystem::copy(golden(std::string("htk/") + f), dir + "/" + f);
  copy_tree(golden("htk/proto"), dir + "/proto");
  std::filesystem::create_directory(dir + "/hmm0");
  std::filesystem::copy(golden("htk/hmm0/macros"), dir + "/hmm0/macros");
  std::filesystem::create_directory_symlink(golden("corpus"), dir + "/corpus");
}

// A golden log without its first line (the -A echo of the command).
inline std::string golden_log(const std::string& name) {
  const std::string log = slurp(golden("htk/logs/" + name));
  return log.substr(log.find('\n') + 1);
}

// Runs a command that must fail in a copy of the init corpus (with HTK's
// HInit outputs as hmm1/): nonzero exit, `message` on stderr, nothing
// written into err/.
inline void expect_tool_failure(const std::string& cmd, const std::string& message) {
  TempDir d;
  copy_tree(init_data("input"), d.path());
  copy_tree(init_data("htk/hmm1"), d / "hmm1");
  std::filesystem::create_directory(d / "err");
  const RunResult r = run_line(cmd, d.path());
  EXPECT_NE(r.status, 0) << cmd;
  EXPECT_NE(r.err.find(message), std::string::npos) << cmd << "\n" << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(d / "err")) << cmd;
}

}  // namespace ghtk::test
