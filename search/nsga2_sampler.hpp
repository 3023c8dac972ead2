#pragma once
// NSGA-II as a sampler (search spec "sampler": "nsga2"; Deb, Pratap, Agarwal and Meyarivan, IEEE TEC 2002):
// per gait, in turn, a first population of nsga2.popsize points drawn uniformly in the [0, 1] cube of the
// dimensions (Dimension::at_unit maps them), then nsga2.generations generations: parents by binary
// tournament (constrained domination rank, then crowding distance), children by simulated binary crossover
// and polynomial mutation, each point run with the spec's replicates; parents and children together are
// cut back to popsize by front and crowding. A point is judged by its runs' estimate (search/front.hpp).
// Seeded by spec.seed, one stream per gait and generation.

#include <map>
#include <vector>

#include "search/front.hpp"
#include "search/queued_sampler.hpp"

namespace gaitsweep::search {

class Nsga2Sampler final : public QueuedSampler {
 public:
  explicit Nsga2Sampler(const SearchSpec& spec);

 private:
  struct Member {
    std::vector<double> x;  ///< in the unit cube
    std::uint64_t point = 0;
    Evaluation eval;
    std::size_t rank = 0;
    double crowding = 0.0;
  };
  void told(const Candidate& c, const engine::RunRecord& r) override;
  void round_told() override;
  void start_gait();
  void queue_members(std::vector<Member>& members);  // gives each a point id and queues its replicates
  /// Sorts `members` into fronts, keeps the best popsize by front then crowding, and ranks them.
  void select(std::vector<Member>& members) const;
  [[nodiscard]] std::vector<Member> offspring();

  const SearchSpec& spec_;
  std::size_t gait_ = 0;
  std::uint64_t generation_ = 0;
  std::uint64_t next_point_ = 0;
  std::vector<Member> population_, children_;
  std::map<std::uint64_t, std::vector<ObjectiveSample>> runs_;
};

}  // namespace gaitsweep::search
