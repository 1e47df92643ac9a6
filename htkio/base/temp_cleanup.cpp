#include "htkio/base/temp_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>

namespace ghtk {
namespace {

constexpr int kSlots = 64;             // files open for writing at once (threads x outputs)
constexpr size_t kPathMax = 4096;

struct Slot {
  std::atomic<bool> used{false};
  std::atomic<bool> live{false};       // path complete and the file still temporary
  char path[kPathMax];
};
Slot slots[kSlots];

void remove_temps_and_die(int sig) {
  for (Slot& s : slots)
    if (s.live.load()) ::unlink(s.path);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers() {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    struct sigaction old;
    ::sigaction(sig, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: leave ignored signals ignored
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_temps_and_die;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace

int register_temp(const std::string& path) {
  static std::once_flag once;
  std::call_once(once, install_handlers);
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (slots[i].used.compare_exchange_strong(expected, true)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].live.store(true);
      return i;
    }
  }
  return -1;
}

void unregister_temp(int slot) {
  if (slot < 0) return;
  slots[slot].live.store(false);
  slots[slot].used.store(false);
}

}  // namespace ghtk
