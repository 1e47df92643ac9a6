// A progress line for long runs (files done, frames per second, time left),
// redrawn in place on standard error when that is a terminal. It is never
// written to a file or a pipe, so logs and standard output stay HTK's; a
// Reporter printing to the same terminal clears it first (set_progress).
#pragma once
#include <chrono>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

namespace ghtk {

class Reporter;

class ProgressLine {
 public:
  // Shown only when `stream` is a terminal and GHTK_PROGRESS is not "0";
  // the reporters clear it before they print, until it is destroyed.
  ProgressLine(std::string tool, long total_files, std::initializer_list<Reporter*> reporters = {},
               std::FILE* stream = stderr);
  ~ProgressLine();  // clears the line and detaches the reporters
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool shown() const { return stream_ != nullptr; }
  // One more file done, with its frames; redrawn at most 4 times a second
  // and at the last file.
  void file_done(long frames);
  // Erases the line (before other text goes to the terminal).
  void clear();

  // "HERest: 12/112 files, 4567 frames/s, 0:05 left" (no "left" before the
  // first file is done).
  static std::string format(const std::string& tool, long done, long total, double seconds,
                            long frames);

 private:
  using Clock = std::chrono::steady_clock;
  void draw();

  std::string tool_;
  long total_, done_ = 0, frames_ = 0;
  std::FILE* stream_;
  std::vector<Reporter*> reporters_;
  Clock::time_point start_ = Clock::now(), last_draw_{};
  bool drawn_ = false;
};

}  // namespace ghtk
