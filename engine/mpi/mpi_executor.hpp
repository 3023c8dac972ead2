#pragma once
// Past one machine: an Executor over MPI ranks (OpenMPI from Debian, built when found). Rank 0 runs the sweep
// as always (spec, sampler, folder lock, log) and hands out runs; every other rank serves them on its own
// cores through the same TBB scheduler. Dispatch is dynamic: a worker gets a chunk of as many runs as it has
// threads, two chunks in flight so it never waits for the next, and a new chunk whenever one comes back.
// Scenarios go out and typed results come back as JSON, exactly (every double round-trips), so the log of an
// MPI search is byte for byte the single-process one. OpenMPI ends the whole job when a rank dies; the log
// keeps every finished run, so rerunning the command resumes.

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/executor.hpp"

namespace gaitsweep::engine::mpi {

/// MPI_Init_thread (funneled: only the main thread calls MPI) on construction, MPI_Finalize on destruction.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// What crossed the wire, for the note on scale.
struct TrafficStats {
  std::uint64_t messages = 0;  ///< sent and received by rank 0
  std::uint64_t bytes = 0;
  std::uint64_t runs = 0;
};

/// Rank 0's executor. Without worker ranks (mpirun -np 1) it runs on this rank's own cores.
class MpiExecutor final : public Executor {
 public:
  /// Waits for every worker's hello (its thread count). `model` must outlive the executor.
  MpiExecutor(const Session& session, const sim::A1Model& model, int local_threads);
  /// Tells every worker to stop.
  ~MpiExecutor() override;
  [[nodiscard]] std::vector<std::optional<RunResult>> run(const std::vector<Scenario>& batch,
                                                          const std::atomic<bool>* stop) override;
  [[nodiscard]] int workers() const override;
  [[nodiscard]] const TrafficStats& traffic() const { return traffic_; }

 private:
  std::vector<int> worker_threads_;  ///< by rank - 1
  LocalExecutor local_;              ///< when there are no workers
  TrafficStats traffic_;
};

/// Every rank but 0: serve runs with `threads` threads (0 = every core) until rank 0 says stop.
void serve(const Session& session, const sim::A1Model& model, int threads);

}  // namespace gaitsweep::engine::mpi
