#pragma once
// CMA-ES as a sampler (search spec "sampler": "cmaes"): per gait, in turn, generations of points in the
// [0, 1] cube of the dimensions (a log dimension log-scaled, a discrete one rounded to its nearest value),
// each point run with the spec's replicates and ranked by its score; a point outside the cube is evaluated
// at its projection with a quadratic penalty (repair). IPOP restarts double the population from a fresh
// random mean. Seeded by spec.seed.

#include <memory>
#include <optional>

#include "search/cmaes.hpp"
#include "search/point_scores.hpp"
#include "search/queued_sampler.hpp"

namespace gaitsweep::search {

class CmaesSampler final : public QueuedSampler {
 public:
  explicit CmaesSampler(const SearchSpec& spec);

  /// The dimensions' values at a point of the cube (clipped to it).
  [[nodiscard]] std::vector<double> decode(const Eigen::VectorXd& x) const;

 private:
  void told(const Candidate& c, const engine::RunRecord& r) override { scores_.add(c, r); }
  void round_told() override;  // a generation is told: CMA-ES learns, then the next generation or restart
  void start_run();            // a new CMA-ES (first run or restart) for the current gait
  void next_generation();      // asks the CMA-ES and queues its points' replicates

  const SearchSpec& spec_;
  std::size_t gait_ = 0;
  std::uint64_t restart_ = 0;
  std::uint64_t generation_ = 0;
  std::optional<Cmaes> cma_;
  std::vector<Eigen::VectorXd> population_;
  std::vector<std::uint64_t> population_points_;
  PointScores scores_;
  std::uint64_t next_point_ = 0;
};

}  // namespace gaitsweep::search
