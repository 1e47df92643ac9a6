// HTK-style errors: a chain of "ERROR [+code]  Function: message" frames.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace ghtk {

struct ErrorFrame {
  int code;          // HTK error number, e.g. 6510
  std::string text;  // "Function: message"
};

// Thrown by library code on bad input; tools print it HTK's way and exit
// nonzero. Callers that add context append an outer frame and rethrow.
class HtkError : public std::runtime_error {
 public:
  HtkError(int code, const std::string& text);
  int code() const { return frames_.back().code; }
  const std::vector<ErrorFrame>& frames() const { return frames_; }
  // Adds an outer frame (printed after the inner ones, as HTK does).
  HtkError& wrap(int code, const std::string& text);

 private:
  std::vector<ErrorFrame> frames_;
};

[[noreturn]] void raise(int code, const std::string& text);

// An error HTK raises with HError deep inside a call (fatal on the spot),
// so no caller adds its frame: with_frame passes it on unchanged.
class HtkFatalError : public HtkError {
 public:
  using HtkError::HtkError;
};
[[noreturn]] void raise_fatal(int code, const std::string& text);

// Runs f(); an HtkError leaving it gets the caller's outer frame, as HTK's
// tools chain a failed call ("Main: ReadDict failed").
template <class F>
auto with_frame(int code, const std::string& text, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (HtkFatalError&) {
    throw;
  } catch (HtkError& e) {
    e.wrap(code, text);
    throw;
  }
}

// Formats every frame as HTK prints it: "  ERROR [+code]  text" lines, then
// " FATAL ERROR - Terminating program TOOL".
std::string format_fatal(const HtkError& e, const std::string& tool);

}  // namespace ghtk
