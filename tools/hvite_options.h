// HVite's command line: the option table (usage text) and the mapping of
// parsed arguments to HViteOptions, with HTK's range checks and
// consistency errors.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/cmdline.h"
#include "tools/hvite.h"

namespace ghtk {

ToolSpec hvite_tool_spec();
// Throws HtkError 3219/3230/5022 as HTK for bad values and combinations.
HViteOptions hvite_options_from(const Args& a);
// The data files (positional words after the dictionary and HMM list).
// HtkError 3230 when there are none (HTK would record audio).
std::vector<std::string> hvite_data_files(const Args& a);

}  // namespace ghtk
