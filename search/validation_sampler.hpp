#pragma once
// The validation stage every search ends with (search spec "validate"): it wraps the search's sampler, passes
// its asks and tells through, and once the search is told whole it races each gait's top candidates (by the
// search's score) and the gait's incumbent (the hand-tuned preset) on fresh replicates: replicate k of every
// contender has the same CPG start and world draws (engine::kFreshReplicates + k), so differences are paired.
// Every contender still racing runs `replicates`, then twice as many, ... up to max_replicates; after each
// round the contenders the leader beats on paired replicates at the stated confidence drop out (and, with a
// tolerance, those shown equal to it); with a hold-out, the answer and the incumbent then run replicates the
// choice never saw, and the claim is their mean. With validate.futility, a gait whose race the budget could
// not decide (engine::undecidable_within) stops doubling there; its verdict says undecided, and by how much.
// With validate.budget, so does a gait whose next round and hold-out would take its simulated time in all
// past budget x the points its search ran x the base's duration. The verdict (engine/records/validation.hpp)
// is read back from the log by the reports, so it survives any interruption.

#include <deque>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "engine/records/candidate_table.hpp"
#include "engine/records/validation.hpp"
#include "search/earlier_stage.hpp"
#include "search/refine_sampler.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

class ValidationSampler final : public Sampler {
 public:
  ValidationSampler(const SearchSpec& spec, std::unique_ptr<Sampler> search);

  std::optional<Candidate> ask() override;
  void tell(const Candidate& c, const engine::RunRecord& r) override;
  [[nodiscard]] bool exhausted() const override { return done_; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  struct Entry {
    Candidate candidate;  ///< replicate 0 of the contender
    engine::Contender runs;
    bool racing = true;
  };
  void start();
  /// The order the gait's candidates become contenders in (the search's ranking; after a refinement, by
  /// shrunk mean).
  [[nodiscard]] std::vector<engine::CandidateRow> contender_order(
      const std::vector<engine::CandidateRow>& rows, std::size_t gait) const;
  void queue_replicates(std::uint64_t from, std::uint64_t to);
  void round_told();
  /// The race is over: the answer (and the incumbent) run validate.holdout more fresh replicates that the
  /// choice did not see, from kHoldoutReplicates on; their mean is the claim.
  void queue_holdout();
  [[nodiscard]] engine::ValidationRules rules() const;
  /// Whether gait g's next round, `added` more runs, and the hold-out after it would pass validate.budget
  /// (counted as whole runs).
  [[nodiscard]] bool over_budget(std::size_t g, std::uint64_t added) const;

  const SearchSpec& spec_;
  EarlierStage search_;
  engine::CandidateAccumulator told_;  ///< the search's runs, ranked when it is done
  /// With refine.split_falls: the search's runs by (gait, point, rung or -1), by replicate: the objective and
  /// whether a fall ended the run.
  std::map<std::tuple<std::size_t, std::uint64_t, double>, std::map<std::uint64_t, ToldRun>> split_;
  std::uint64_t next_index_ = 0;  ///< the stage's next index, after every one the search gave
  bool validating_ = false, done_ = false, holdout_ = false;
  std::vector<std::vector<Entry>> contenders_;  ///< per gait
  std::vector<bool> settled_;                   ///< per gait: its race stopped by futility or the budget
  /// Per gait: the points its search ran (counted once the search is told whole) and the steps of every run
  /// told so far (validate.budget's measure, in whole runs of the base's duration once scaled).
  std::vector<std::uint64_t> search_points_;
  std::vector<std::uint64_t> spent_steps_;
  std::vector<double> step_in_runs_;  ///< per gait: one step as a share of a whole run (empty: no budget)
  std::deque<Candidate> queue_;
  std::size_t outstanding_ = 0;
  std::uint64_t replicates_ = 0;  ///< every racing contender's count once the round is told
};

}  // namespace gaitsweep::search
