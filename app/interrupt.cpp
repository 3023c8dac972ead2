#include "app/interrupt.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace gaitsweep::cli {
namespace {

std::atomic<const char*>& message() {
  static std::atomic<const char*> m{""};
  return m;
}

void say(const char* text) {
  // write(2) alone: the only output a signal handler may use.
  const std::size_t n = std::strlen(text);
  if (n > 0 && ::write(STDERR_FILENO, text, n) < 0) return;
}

extern "C" void on_interrupt(int signal) {
  if (stop_requested().exchange(true)) {
    // The second signal: what the default would have done at the first.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  say(signal == SIGINT ? "\ngaitsweep: SIGINT: " : "\ngaitsweep: SIGTERM: ");
  say(message().load());
  say(" (again to stop at once)\n");
}

}  // namespace

std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

void install_interrupt_handlers(const char* what) {
  message().store(what);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

}  // namespace gaitsweep::cli
