// HHEd's trace flags (-T): which lines the editing commands print.
#pragma once

namespace ghtk {

constexpr int T_BID = 0x0007;  // the command line and its summary
constexpr int T_IND = 0x0006;  // one line per model or stream edited
constexpr int T_DET = 0x0004;  // details of each choice
constexpr int T_MAC = 0x0040;  // macros made and removed

}  // namespace ghtk
