#pragma once
// Runs that continue instead of starting over. A run whose scenario ends at one of its checkpoints leaves its
// end state here (Rollout::suspend); a run of the same scenario with a longer duration, whose checkpoints
// include that time, takes it and resumes there (Rollout::resume) rather than simulating its start again.
// Both paths restore the same snapshot at that checkpoint, so a continued run's result is bit-identical to
// the same run simulated from t = 0: a state lost (evicted, another process, a killed search) only costs the
// time to re-simulate it. Successive halving's survivors continue this way from rung to rung.

#include <cstddef>
#include <cstdint>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "engine/rollout.hpp"
#include "engine/scenario.hpp"

namespace gaitsweep::engine {

/// The key a run leaves its end state under: the scenario's JSON.
[[nodiscard]] std::string end_state_key(const Scenario& s);
/// The key of the run this one can continue: the same scenario ending at its last checkpoint before its
/// duration (with the checkpoints up to there); none without such a checkpoint.
[[nodiscard]] std::optional<std::string> continued_key(const Scenario& s);
/// Whether a run leaves its end state: its last checkpoint is at its duration.
[[nodiscard]] bool keeps_end_state(const Scenario& s);

/// End states by key, shared by a scheduler's threads (thread-safe). Holds at most `capacity` states and
/// drops the oldest first; each is taken once.
class ContinuationStore {
 public:
  explicit ContinuationStore(std::size_t capacity = 16384) : capacity_(capacity) {}
  void put(std::string key, RolloutState state);
  [[nodiscard]] std::optional<RolloutState> take(const std::string& key);
  [[nodiscard]] std::size_t size() const;

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  struct Entry {
    RolloutState state;
    std::list<std::string>::iterator order;
  };
  std::map<std::string, Entry> states_;
  std::list<std::string> order_;  ///< the keys held, oldest first
};

/// A scenario's run from start to finish, continued from the store's state for it when there is one, and its
/// end state left there when it keeps one. The result's continued_steps says how many steps came from the
/// store. Throws as run_scenario does.
[[nodiscard]] RunResult run_continuing(const sim::A1Model& model, const Scenario& s, WorldCache& cache,
                                       ContinuationStore& store);

}  // namespace gaitsweep::engine
