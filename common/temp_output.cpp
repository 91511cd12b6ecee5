#include "common/temp_output.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "common/errors.h"

namespace gw {
namespace {

// The removal table read by the signal handler: fixed storage and lock-free state flags only, since a
// handler may use nothing else (no allocation, no locks). A slot is 0 free, 1 being filled, 2 live.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<int> g_state[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free flags");

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Graceful stop (request_stop_on_signal): the first SIGINT or SIGTERM is only recorded here.
volatile std::sig_atomic_t g_stop_mode = 0;
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void remove_outputs_and_reraise(int sig) {
  if (g_stop_mode && g_stop_signal == 0 && (sig == SIGINT || sig == SIGTERM)) {
    g_stop_signal = sig;  // the tool stops at its next safe point and writes its output
    return;
  }
  const int saved = errno;
  for (int k = 0; k < kSlots; ++k)
    if (g_state[k].load() == 2) unlink(g_paths[k]);  // unlink, signal and raise are async-signal-safe
  std::signal(sig, SIG_DFL);
  errno = saved;
  raise(sig);  // the default action: the parent sees the process ended by this signal
}

/// Registers `path` for removal on a signal; returns its slot, or -1 when the table is full or the path
/// too long (the file is then still removed on every other way out, only not on a signal).
int register_path(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int k = 0; k < kSlots; ++k) {
    int expected = 0;
    if (!g_state[k].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_paths[k], path.c_str(), path.size() + 1);
    g_state[k].store(2);
    return k;
  }
  return -1;
}

void release(int slot) {
  if (slot >= 0) g_state[slot].store(0);
}

}  // namespace

void install_output_cleanup() {
  for (int sig : kSignals) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) != 0) continue;
    if (old.sa_handler == SIG_IGN || old.sa_handler == remove_outputs_and_reraise) continue;  // e.g. nohup's SIGHUP
    struct sigaction sa {};
    sa.sa_handler = remove_outputs_and_reraise;
    sigemptyset(&sa.sa_mask);
    for (int other : kSignals) sigaddset(&sa.sa_mask, other);
    sigaction(sig, &sa, nullptr);
  }
  std::signal(SIGXFSZ, SIG_IGN);
}

void request_stop_on_signal() {
  g_stop_mode = 1;
  install_output_cleanup();
}

int stop_signal() { return static_cast<int>(g_stop_signal); }

TempOutput::TempOutput(const std::string& final_path) : final_(final_path) {
  install_output_cleanup();
  std::string name = final_path + ".tmp.XXXXXX";
  const int fd = mkstemp(name.data());
  if (fd < 0)
    throw IoError(final_path + ": cannot create a temporary file next to it (" + std::strerror(errno) + ")");
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);  // mkstemp's 0600 would make every output private
  close(fd);
  tmp_ = name;
  slot_ = register_path(tmp_);
}

TempOutput::~TempOutput() {
  if (!committed_) std::remove(tmp_.c_str());
  release(slot_);
}

void TempOutput::commit() {
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0)
    throw IoError("cannot rename " + tmp_ + " to " + final_ + " (" + std::strerror(errno) + ")");
  committed_ = true;
  release(slot_);
  slot_ = -1;
}

}  // namespace gw
