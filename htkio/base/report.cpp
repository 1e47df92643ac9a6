#include "htkio/base/report.h"

#include <cstdarg>
#include <cstdlib>

#include "htkio/base/progress.h"

namespace ghtk {

std::string Reporter::warning_line(int code, const std::string& text) const {
  return " WARNING [" + std::to_string(-std::abs(code)) + "]  " + text + " in " + tool_ + "\n";
}

void Reporter::warning(int code, const std::string& text) {
  ++warnings_;
  print(warning_line(code, text));
  flush();
}

void Reporter::print(const std::string& text) {
  if (sink_) {
    sink_->append(text);
  } else if (out_) {
    if (progress_) progress_->clear();
    std::fputs(text.c_str(), out_);
  }
}

void Reporter::printf(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  if (sink_) {
    va_list again;
    va_copy(again, ap);
    const int n = std::vsnprintf(nullptr, 0, fmt, again);
    va_end(again);
    if (n > 0) {
      const size_t old = sink_->size();
      sink_->resize(old + n + 1);
      std::vsnprintf(&(*sink_)[old], n + 1, fmt, ap);
      sink_->resize(old + n);
    }
  } else if (out_) {
    if (progress_) progress_->clear();
    std::vfprintf(out_, fmt, ap);
  }
  va_end(ap);
}

}  // namespace ghtk
