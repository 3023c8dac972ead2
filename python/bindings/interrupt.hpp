#pragma once
// Long calls from Python: the work runs on a thread of its own with the GIL released, while the calling
// thread wakes every 50 ms to let Python handle its signals. Ctrl-C (or any signal handler that raises) sets
// the work's stop flag; the work stops dispatching, finishes what it started, and the exception is raised.

#include <atomic>
#include <functional>

namespace gaitsweep::python {

/// Runs work(stop) and returns when it has finished; rethrows its exception, or raises the signal handler's
/// (KeyboardInterrupt) after the work has honoured `stop`. Call with the GIL held.
void run_interruptible(const std::function<void(const std::atomic<bool>& stop)>& work);

}  // namespace gaitsweep::python
