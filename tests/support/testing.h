// Shared helpers for the tests: golden-data paths, running our tools as a
// recipe would, temporary directories.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "htkio/base/error.h"

namespace ghtk::test {

// tests/golden/grasp/<rel>: HTK 3.4.1's outputs on the small grasp corpus
std::string golden(const std::string& rel);
// The tool as a command: its bare name. run() puts the build's tool
// directory first on PATH, so the tools are called as HTK recipes call
// them, and name themselves (argv[0]) in their messages as HTK's do.
std::string tool(const std::string& name);
// build/bin
std::string tool_dir();
// SOURCE_DIR/<rel>
std::string source(const std::string& rel);

std::string slurp(const std::string& path);
void spit(const std::string& path, const std::string& data);

struct RunResult {
  int status = -1;  // exit status (128+signal if killed)
  std::string out, err;
};
// The command prefix that limits a tool's address space to 300 MB, so a
// size taken on trust from an input fails the test instead of passing
// slowly. Empty in sanitizer builds, which reserve far more address space
// (there the sanitizer's own allocation limit catches the same mistake).
std::string memory_limit();

// HResults' output without its "  Date:" line, the only part that is not
// deterministic.
std::string without_date(const std::string& hresults_output);

// Runs a shell command line in directory cwd ("" = current), capturing
// stdout and stderr.
RunResult run(const std::string& command, const std::string& cwd = "");

// The HtkError that f() throws; a test failure (and error code 0) when it
// throws none.
template <class F>
HtkError expect_htk_error(F&& f) {
  try {
    f();
  } catch (const HtkError& e) {
    return e;
  }
  ADD_FAILURE() << "no HtkError thrown";
  return HtkError(0, "none");
}

// The golden final models (htk/hmm10/hmmdefs) plus an "sp" tee model: one
// emitting state, a copy of SIL's third state, entry->exit 0.3.
std::string golden_models_with_sp();

// A fresh empty directory under the system temp dir, removed at exit of
// the test unless GHTK_KEEP_TMP is set.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& rel) const { return path_ + "/" + rel; }

 private:
  std::string path_;
};

// Damaged copies of golden parameter files, written into d: trunc.usr (10
// bytes, no whole header), short.usr (500 bytes of a longer file), crc.usr
// (a data bit flipped under its CRC) and kind.usr (unknown base kind 20).
void write_damaged_parm_files(const TempDir& d);

}  // namespace ghtk::test
