// What every fuzz target shares: the input as text, a temporary file for
// the parsers that read from a path, and the rule that a malformed input
// may end in an HtkError and nothing else (any other exception, a crash, a
// hang or undefined behaviour is a finding).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "htkio/base/error.h"

namespace ghtk::fuzz {

inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A file of this process holding the input (rewritten for each input).
std::string temp_file_with(const std::string& bytes);

// Runs f; an HtkError is the expected end of a malformed input.
template <class F>
void expect_only_htk_errors(F&& f) {
  try {
    f();
  } catch (const HtkError&) {
  }
}

}  // namespace ghtk::fuzz
