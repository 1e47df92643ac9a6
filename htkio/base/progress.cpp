#include "htkio/base/progress.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

bool wanted(std::FILE* stream) {
  const char* env = std::getenv("GHTK_PROGRESS");
  if (env && std::strcmp(env, "0") == 0) return false;
  return stream && ::isatty(::fileno(stream));
}

std::string clock_time(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return strf("%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return strf("%ld:%02ld", s / 60, s % 60);
}

}  // namespace

ProgressLine::ProgressLine(std::string tool, long total_files,
                           std::initializer_list<Reporter*> reporters, std::FILE* stream)
    : tool_(std::move(tool)),
      total_(total_files),
      stream_(wanted(stream) ? stream : nullptr),
      reporters_(reporters) {
  for (Reporter* r : reporters_) r->set_progress(this);
}

ProgressLine::~ProgressLine() {
  for (Reporter* r : reporters_) r->set_progress(nullptr);
  clear();
}

std::string ProgressLine::format(const std::string& tool, long done, long total, double seconds,
                                 long frames) {
  std::string s = strf("%s: %ld/%ld files", tool.c_str(), done, total);
  if (seconds > 0) s += strf(", %.0f frames/s", frames / seconds);
  if (done > 0 && done < total) s += ", " + clock_time(seconds / done * (total - done)) + " left";
  return s;
}

void ProgressLine::file_done(long frames) {
  ++done_;
  frames_ += frames;
  if (!stream_) return;
  const Clock::time_point now = Clock::now();
  if (done_ < total_ && drawn_ && now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  draw();
}

void ProgressLine::draw() {
  const double secs = std::chrono::duration<double>(Clock::now() - start_).count();
  std::fprintf(stream_, "\r%s\033[K", format(tool_, done_, total_, secs, frames_).c_str());
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressLine::clear() {
  if (!stream_ || !drawn_) return;
  std::fputs("\r\033[K", stream_);
  std::fflush(stream_);
  drawn_ = false;
}

}  // namespace ghtk
