#include "app/io/temp_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace kinviz {

namespace {

constexpr std::size_t kSlots = 256;
constexpr std::size_t kMaxPath = 4096;

// A slot is Free, being filled or cleared (Busy), or holds a path (Used). The handler only
// reads Used slots; a writer claims a slot with a compare-exchange, so no lock is needed.
enum SlotState : int { Free = 0, Busy = 1, Used = 2 };

struct Slot {
  std::atomic<int> state{Free};
  char path[kMaxPath];
};

std::array<Slot, kSlots> g_slots;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

extern "C" void onTerminatingSignal(int sig) {
  const int saved = errno;
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) == Used) ::unlink(s.path);
  }
  // Default action: the process ends as the signal says (status 128 + sig for the shell).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  errno = saved;
  ::raise(sig);
}

}  // namespace

void installTemporaryFileCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = onTerminatingSignal;
    sigemptyset(&sa.sa_mask);
    for (int sig : kSignals) sigaddset(&sa.sa_mask, sig);
    sa.sa_flags = 0;
    for (int sig : kSignals) {
      struct sigaction old {};
      ::sigaction(sig, nullptr, &old);
      // A signal the parent process chose to ignore (nohup, a shell's background job) stays
      // ignored.
      if (old.sa_handler == SIG_IGN) continue;
      ::sigaction(sig, &sa, nullptr);
    }
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigemptyset(&ign.sa_mask);
    ::sigaction(SIGXFSZ, &ign, nullptr);
  });
}

int registerTemporaryFile(const char* path) noexcept {
  const std::size_t n = std::strlen(path);
  if (n >= kMaxPath) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = Free;
    if (g_slots[i].state.compare_exchange_strong(expected, Busy, std::memory_order_acquire)) {
      std::memcpy(g_slots[i].path, path, n + 1);
      g_slots[i].state.store(Used, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregisterTemporaryFile(int slot) noexcept {
  if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
  g_slots[static_cast<std::size_t>(slot)].state.store(Free, std::memory_order_release);
}

std::size_t registeredTemporaryFiles() noexcept {
  std::size_t n = 0;
  for (const Slot& s : g_slots) n += s.state.load(std::memory_order_acquire) == Used ? 1 : 0;
  return n;
}

}  // namespace kinviz
