// HTK extended file names: "logical=physical[s,e]" (either part optional).
// The logical name is what a tool reports and what label lookups use; the
// physical file is what is opened; [s,e] selects frames s..e (0-based,
// inclusive; e < 0 means "to the end").
#pragma once
#include <string>

namespace ghtk {

struct ExtName {
  std::string logical;   // name shown to the user
  std::string physical;  // file to open
  long start = -1;       // first frame, -1 if no segment
  long end = -1;         // last frame (inclusive), -1 for the last frame of the file
  bool has_segment() const { return start >= 0; }
};

// Splits an argument as HTK's RegisterExtFileName does. A name without '='
// or '[' is returned unchanged in both fields. Throws HtkError 5024 when the
// index spec lacks ',' or ']' or its numbers are not integers.
ExtName parse_extname(const std::string& arg);

}  // namespace ghtk
