#pragma once
// The front's validation, which ends every multi-objective search: it wraps the screen's sampler, passes its
// asks and tells through, and once the screen is told whole re-runs each gait's front candidates
// (search/front.hpp, front_candidates) on front.holdout fresh replicates (engine::kFreshReplicates + k, the
// same CPG starts and world draws for every point, none the screen used). The front itself is read back
// from the log (front_of), so it survives any interruption.

#include <deque>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "search/earlier_stage.hpp"
#include "search/front.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

class FrontSampler final : public Sampler {
 public:
  FrontSampler(const SearchSpec& spec, std::unique_ptr<Sampler> screen);

  std::optional<Candidate> ask() override;
  void tell(const Candidate& c, const engine::RunRecord& r) override;
  [[nodiscard]] bool exhausted() const override { return done_; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  void start();  // the screen is told whole: queue the fresh replicates of every gait's candidates

  struct Point {
    Candidate candidate;  ///< replicate 0 of the point, as the screen first asked for it
    std::vector<ObjectiveSample> runs;
  };
  const SearchSpec& spec_;
  EarlierStage screen_;
  std::vector<std::map<std::uint64_t, Point>> points_;  ///< per gait, by point id
  std::uint64_t next_index_ = 0;  ///< the validation's next index, after every one the screen gave
  std::uint64_t outstanding_ = 0;
  bool validating_ = false, done_ = false;
  std::deque<Candidate> queue_;
};

}  // namespace gaitsweep::search
