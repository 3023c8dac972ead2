#include "rl/learn/advantage.hpp"

namespace gaitsweep::rl {

Advantages gae(const rl::RowMatrix& rewards, const rl::RowMatrix& values, const rl::RowMatrix& done,
               const Eigen::VectorXd& last_value, double gamma, double lambda) {
  const Eigen::Index T = rewards.rows(), n = rewards.cols();
  Advantages out{rl::RowMatrix::Zero(T, n), rl::RowMatrix::Zero(T, n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    double next_value = last_value[i], a = 0.0;
    for (Eigen::Index t = T - 1; t >= 0; --t) {
      const double live = 1.0 - done(t, i);
      const double delta = rewards(t, i) + gamma * next_value * live - values(t, i);
      a = delta + gamma * lambda * live * a;
      out.advantage(t, i) = a;
      next_value = values(t, i);
    }
  }
  out.returns = out.advantage + values;
  return out;
}

}  // namespace gaitsweep::rl
