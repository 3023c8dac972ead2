#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy, in the ask/tell form of N. Hansen, "The CMA
// Evolution Strategy: A Tutorial" (2016), with the tutorial's default parameters. Minimises. Seeded and
// deterministic; pure Eigen. No Debian package offers an ask/tell CMA-ES for C++ (libcmaes is not packaged),
// so it is written here, with convergence tests on standard functions.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gaits/random.hpp"

namespace gaitsweep::search {

class Cmaes {
 public:
  /// Starts at `mean` with step size `sigma`; lambda 0 means 4 + floor(3 ln n).
  Cmaes(const Eigen::VectorXd& mean, double sigma, int lambda, std::uint64_t seed);

  /// The next generation's lambda points.
  [[nodiscard]] std::vector<Eigen::VectorXd> ask();
  /// Their values (lower is better), in the order ask() gave them.
  void tell(const std::vector<Eigen::VectorXd>& x, const std::vector<double>& f);

  [[nodiscard]] int lambda() const { return lambda_; }
  [[nodiscard]] double sigma() const { return sigma_; }
  [[nodiscard]] const Eigen::VectorXd& mean() const { return mean_; }
  /// The step is below `tolerance` in every direction, or the covariance is degenerate: restart.
  [[nodiscard]] bool converged(double tolerance = 1e-7) const;

 private:
  double gaussian();

  int n_, lambda_, mu_;
  Eigen::VectorXd weights_;
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  Eigen::MatrixXd C_, B_;
  Eigen::VectorXd D_;  // square roots of C's eigenvalues
  double sigma_;
  int generation_ = 0;
  gaits::SplitMix64 rng_;
};

}  // namespace gaitsweep::search
