#include "htkio/base/report.h"

#include <cstdarg>
#include <cstdlib>

namespace ghtk {

std::string Reporter::warning_line(int code, const std::string& text) const {
  return " WARNING [" + std::to_string(-std::abs(code)) + "]  " + text + " in " + tool_ + "\n";
}

void Reporter::warning(int code, const std::string& text) {
  ++warnings_;
  if (!out_) return;
  std::fputs(warning_line(code, text).c_str(), out_);
  std::fflush(out_);
}

void Reporter::print(const std::string& text) {
  if (out_) std::fputs(text.c_str(), out_);
}

void Reporter::printf(const char* fmt, ...) {
  if (!out_) return;
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(out_, fmt, ap);
  va_end(ap);
}

}  // namespace ghtk
