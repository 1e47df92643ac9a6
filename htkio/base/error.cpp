#include "htkio/base/error.h"

#include <cstdio>

namespace ghtk {

HtkError::HtkError(int code, const std::string& text)
    : std::runtime_error(text), frames_{{code, text}} {}

HtkError& HtkError::wrap(int code, const std::string& text) {
  frames_.push_back({code, text});
  return *this;
}

void raise(int code, const std::string& text) { throw HtkError(code, text); }

void raise_fatal(int code, const std::string& text) { throw HtkFatalError(code, text); }

std::string format_fatal(const HtkError& e, const std::string& tool) {
  std::string out;
  for (const auto& f : e.frames()) {
    char head[32];
    std::snprintf(head, sizeof head, "  ERROR [%+d]  ", f.code);
    out += head + f.text + "\n";
  }
  out += " FATAL ERROR - Terminating program " + tool + "\n";
  return out;
}

}  // namespace ghtk
