#include "app/stop_signal.hpp"

#include <atomic>
#include <csignal>

namespace sphwall {

namespace {
// The one piece of global state of the program: a signal handler can reach nothing else, and
// a lock-free atomic is what it may safely write (async-signal-safe).
std::atomic<int> requested_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal) { requested_signal.store(signal); }
}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stop_requested() { return requested_signal.load(); }

}  // namespace sphwall
