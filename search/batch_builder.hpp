#pragma once
// Turns a sampler's asks into a batch of runs: each candidate becomes its scenario and run id; a run the
// folder's log already holds is taken from there, a run asked twice in one batch (repeated grid values, a
// random draw that repeats) runs once; the rest are the batch's runs. After the executor has run them, the
// batch completes into the records to append and, for every candidate, the record to tell the sampler.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/records/run_record.hpp"
#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "search/search_folder.hpp"
#include "search/search_spec.hpp"
#include "search/shard.hpp"

namespace gaitsweep::search {

/// One candidate of a batch.
struct BatchEntry {
  Candidate candidate;
  engine::Scenario scenario;
  std::string run_id;
  std::optional<engine::RunRecord> record;  ///< known (from the log) or, once the batch completes, new
  bool from_log = false;                    ///< the folder's log holds its run
  std::optional<std::size_t> same_as;       ///< an earlier entry of this batch with the same run id
  [[nodiscard]] bool runs() const { return !from_log && !same_as; }
};

struct Batch {
  std::vector<BatchEntry> entries;
  [[nodiscard]] bool empty() const { return entries.empty(); }
  /// The scenarios to execute, in entry order (those that runs()).
  [[nodiscard]] std::vector<engine::Scenario> scenarios() const;
};

class BatchBuilder {
 public:
  /// `sampler` and `folder` must outlive the builder; a batch holds up to `batch_size` runs to execute.
  BatchBuilder(const SearchSpec& spec, Sampler& sampler, const Shard& shard, std::size_t batch_size);

  /// Asks the sampler until the batch has batch_size runs to execute or the sampler has nothing more to
  /// give now; empty when the sampler is exhausted. Throws std::logic_error when the sampler breaks its
  /// contract (indices that do not increase, nothing to give yet not exhausted).
  [[nodiscard]] Batch next(const SearchFolder& folder);

  /// Fills each entry's record from `results` (one per run of batch.scenarios(), empty where the run was
  /// stopped) and returns the new records in entry order. *interrupted is set when a run was stopped.
  [[nodiscard]] std::vector<engine::RunRecord> complete(Batch& batch,
                                                        std::vector<std::optional<engine::RunResult>> results,
                                                        bool* interrupted) const;

 private:
  [[nodiscard]] engine::RunRecord record_of(const BatchEntry& e, engine::RunResult result) const;

  const SearchSpec& spec_;
  Sampler& sampler_;
  Shard shard_;
  std::size_t batch_size_;
  std::vector<engine::Scenario> bases_;                      ///< each gait's base scenario
  std::vector<std::optional<engine::Scenario>> incumbents_;  ///< each gait's incumbent, if any
  std::optional<std::uint64_t> last_index_;
};

}  // namespace gaitsweep::search
