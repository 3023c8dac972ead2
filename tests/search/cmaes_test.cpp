// CMA-ES on the standard test functions, with budgets of evaluations it must meet.

#include "search/cmaes.hpp"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>
#include <Eigen/QR>

namespace gaitsweep::search {
namespace {

using Fn = std::function<double(const Eigen::VectorXd&)>;

// Evaluations until f < target (or the budget runs out), from mean 3 (each coordinate), sigma 2.
long evaluations_to(const Fn& f, int n, double target, long budget, std::uint64_t seed) {
  Cmaes cma(Eigen::VectorXd::Constant(n, 3.0), 2.0, 0, seed);
  long evals = 0;
  while (evals < budget) {
    const std::vector<Eigen::VectorXd> x = cma.ask();
    std::vector<double> v;
    for (const Eigen::VectorXd& xi : x) v.push_back(f(xi));
    evals += static_cast<long>(x.size());
    for (double vi : v)
      if (vi < target) return evals;
    cma.tell(x, v);
  }
  return evals;
}

TEST(Cmaes, SolvesTheSphere) {
  const Fn sphere = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  for (std::uint64_t seed : {1, 2, 3}) EXPECT_LT(evaluations_to(sphere, 8, 1e-10, 4000, seed), 2500) << seed;
}

TEST(Cmaes, SolvesRosenbrock) {
  const Fn rosenbrock = [](const Eigen::VectorXd& x) {
    double s = 0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
      s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return s;
  };
  for (std::uint64_t seed : {1, 2, 3})
    EXPECT_LT(evaluations_to(rosenbrock, 5, 1e-8, 20000, seed), 8000) << seed;
}

TEST(Cmaes, LearnsARotatedIllConditionedEllipsoid) {
  const int n = 6;
  // A fixed rotation (Gram-Schmidt of a deterministic matrix) and axis scales up to 1e3 (condition 1e6).
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = std::sin(1.0 + 3 * i + 7 * j);
  const Eigen::MatrixXd R = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
  const Fn ellipsoid = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd y = R * x;
    double s = 0;
    for (int i = 0; i < n; ++i) s += std::pow(1e6, static_cast<double>(i) / (n - 1)) * y[i] * y[i];
    return s;
  };
  for (std::uint64_t seed : {1, 2}) EXPECT_LT(evaluations_to(ellipsoid, n, 1e-8, 30000, seed), 12000) << seed;
}

TEST(Cmaes, IsDeterministicForASeed) {
  Cmaes a(Eigen::VectorXd::Zero(3), 0.5, 0, 7), b(Eigen::VectorXd::Zero(3), 0.5, 0, 7),
      c(Eigen::VectorXd::Zero(3), 0.5, 0, 8);
  EXPECT_EQ(a.lambda(), 7);  // 4 + floor(3 ln 3)
  const auto xa = a.ask(), xb = b.ask(), xc = c.ask();
  EXPECT_EQ(xa[0], xb[0]);
  EXPECT_NE(xa[0], xc[0]);
}

}  // namespace
}  // namespace gaitsweep::search
