#pragma once
// Ctrl-C and SIGTERM for the long commands (search, train): the first asks the command to stop where nothing
// is lost (a search after its runs in flight, a training after its iteration) and says so; a second stops
// the process at once, as the signal's default would (what the command had saved stays resumable).

#include <atomic>

namespace gaitsweep::cli {

/// Installs the handlers for SIGINT and SIGTERM. `what` is printed on the first signal after
/// "gaitsweep: SIGNAL: " (e.g. "stopping after the iteration running"); it must outlive the command.
void install_interrupt_handlers(const char* what);
/// Set by the first SIGINT or SIGTERM after install_interrupt_handlers: the one piece of process-wide state,
/// since a signal handler can reach nothing else.
[[nodiscard]] std::atomic<bool>& stop_requested();

}  // namespace gaitsweep::cli
