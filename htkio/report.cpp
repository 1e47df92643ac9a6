#include "htkio/report.h"

#include <cstdarg>
#include <cstdlib>

namespace ghtk {

void Reporter::warning(int code, const std::string& text) {
  ++warnings_;
  if (!out_) return;
  std::fprintf(out_, " WARNING [%+d]  %s in %s\n", -std::abs(code), text.c_str(), tool_.c_str());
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
