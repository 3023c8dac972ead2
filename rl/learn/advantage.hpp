#pragma once
// Generalised advantage estimation (Schulman et al. 2016), as PPO uses it: plain Eigen, testable by hand.

#include <Eigen/Core>

#include "rl/vector_env.hpp"

namespace gaitsweep::rl {

struct Advantages {
  rl::RowMatrix advantage, returns;  ///< T x N, like the inputs
};

/// rewards, values, done: T x N (step t, environment i); last_value: V of the observation after step T-1.
/// delta_t = r_t + gamma V_{t+1} (1 - done_t) - V_t;  A_t = delta_t + gamma lambda (1 - done_t) A_{t+1};
/// returns = A + V. A done step (terminated or truncated; a truncation's bootstrap is in its reward) cuts
/// the sums there.
[[nodiscard]] Advantages gae(const rl::RowMatrix& rewards, const rl::RowMatrix& values,
                             const rl::RowMatrix& done, const Eigen::VectorXd& last_value, double gamma,
                             double lambda);

}  // namespace gaitsweep::rl
