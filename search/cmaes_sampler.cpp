#include "search/cmaes_sampler.hpp"

#include <algorithm>
#include <cmath>

namespace gaitsweep::search {

CmaesSampler::CmaesSampler(const SearchSpec& spec) : spec_(spec) {
  start_run();
}

std::vector<double> CmaesSampler::decode(const Eigen::VectorXd& x) const {
  std::vector<double> v;
  for (std::size_t i = 0; i < spec_.dimensions.size(); ++i)
    v.push_back(spec_.dimensions[i].at_unit(x[static_cast<Eigen::Index>(i)]));
  return v;
}

void CmaesSampler::start_run() {
  const CmaesSpec& s = *spec_.cmaes;
  const Eigen::Index n = static_cast<Eigen::Index>(spec_.dimensions.size());
  gaits::SplitMix64 rng(gaits::derive_seed(gaits::derive_seed(spec_.seed, gait_), 1000 + restart_));
  Eigen::VectorXd mean = Eigen::VectorXd::Constant(n, 0.5);  // the first run starts in the middle of the cube
  if (restart_ > 0)
    for (Eigen::Index i = 0; i < n; ++i) mean[i] = rng.uniform(0.2, 0.8);
  const int base =
      s.popsize ? static_cast<int>(s.popsize) : 4 + static_cast<int>(std::floor(3 * std::log(n)));
  cma_.emplace(mean, s.sigma0, base << restart_, rng.next());  // IPOP: twice the population each restart
  generation_ = 0;
  next_generation();
}

void CmaesSampler::next_generation() {
  population_ = cma_->ask();
  population_points_.clear();
  for (const Eigen::VectorXd& x : population_) {
    const std::uint64_t p = next_point_++;
    population_points_.push_back(p);
    for (std::uint64_t r = 0; r < spec_.replicates; ++r) {
      Candidate c;
      c.point_id = p;
      c.gait_index = gait_;
      c.values = decode(x);
      c.replicate = r;
      queue(std::move(c));
    }
  }
}

void CmaesSampler::round_told() {
  // The whole generation is told: minimise -score, plus the repair penalty outside the cube.
  std::vector<double> f;
  for (std::size_t k = 0; k < population_.size(); ++k) {
    const Eigen::VectorXd& x = population_[k];
    const double outside = (x - x.cwiseMax(0.0).cwiseMin(1.0)).squaredNorm();
    f.push_back(-scores_.stats(population_points_[k], spec_.score).score + 1e4 * outside);
    scores_.clear(population_points_[k]);
  }
  cma_->tell(population_, f);
  ++generation_;
  if (generation_ < spec_.cmaes->generations && !cma_->converged()) {
    next_generation();
    return;
  }
  if (restart_ < spec_.cmaes->restarts) {
    ++restart_;
  } else if (gait_ + 1 < spec_.gaits.size()) {
    ++gait_;
    restart_ = 0;
  } else {
    cma_.reset();
    finish();
    return;
  }
  start_run();
}

}  // namespace gaitsweep::search
