// Temporary output files removed when the process is stopped by SIGTERM,
// SIGINT or SIGHUP, so that an interrupted tool leaves no "<name>.tmpXXXXXX"
// behind (SIGKILL cannot be caught; what it leaves is only ever a temporary,
// never a partial output under the real name).
//
// This is the one piece of process-wide state in the libraries: signal
// handlers see only such state. The handler unlinks the registered paths
// (async-signal-safe) and then dies by the same signal.
#pragma once
#include <string>

namespace ghtk {

// Registers a temporary file; returns a slot for unregister_temp (-1 when
// all slots are taken: the file is then simply not cleaned up on a signal).
int register_temp(const std::string& path);
void unregister_temp(int slot);

}  // namespace ghtk
