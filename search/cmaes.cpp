#include "search/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace gaitsweep::search {

Cmaes::Cmaes(const Eigen::VectorXd& mean, double sigma, int lambda, std::uint64_t seed)
    : n_(static_cast<int>(mean.size())),
      lambda_(lambda > 0 ? lambda : 4 + static_cast<int>(std::floor(3 * std::log(mean.size())))),
      mean_(mean),
      sigma_(sigma),
      rng_(seed) {
  const double n = n_;
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mu_eff_ = 1.0 / weights_.squaredNorm();
  // Tutorial, table 1.
  c_sigma_ = (mu_eff_ + 2) / (n + mu_eff_ + 5);
  d_sigma_ = 1 + 2 * std::max(0.0, std::sqrt((mu_eff_ - 1) / (n + 1)) - 1) + c_sigma_;
  c_c_ = (4 + mu_eff_ / n) / (n + 4 + 2 * mu_eff_ / n);
  c_1_ = 2 / ((n + 1.3) * (n + 1.3) + mu_eff_);
  c_mu_ = std::min(1 - c_1_, 2 * (mu_eff_ - 2 + 1 / mu_eff_) / ((n + 2) * (n + 2) + mu_eff_));
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  p_sigma_ = Eigen::VectorXd::Zero(n_);
  p_c_ = Eigen::VectorXd::Zero(n_);
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
}

double Cmaes::gaussian() {
  // Box-Muller on our own uniform stream: the same numbers on every platform and thread count.
  const double u1 = std::max(rng_.uniform01(), 1e-300), u2 = rng_.uniform01();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

std::vector<Eigen::VectorXd> Cmaes::ask() {
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd z(n_);
    for (int i = 0; i < n_; ++i) z[i] = gaussian();
    out.push_back(mean_ + sigma_ * (B_ * D_.cwiseProduct(z)));  // x = m + sigma B D z
  }
  return out;
}

void Cmaes::tell(const std::vector<Eigen::VectorXd>& x, const std::vector<double>& f) {
  std::vector<int> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
  const Eigen::VectorXd old = mean_;
  mean_.setZero();
  for (int i = 0; i < mu_; ++i) mean_ += weights_[i] * x[order[i]];
  const Eigen::VectorXd y_w = (mean_ - old) / sigma_;
  const Eigen::MatrixXd C_inv_sqrt = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
  ++generation_;
  p_sigma_ = (1 - c_sigma_) * p_sigma_ + std::sqrt(c_sigma_ * (2 - c_sigma_) * mu_eff_) * (C_inv_sqrt * y_w);
  const double h_norm = p_sigma_.norm() / std::sqrt(1 - std::pow(1 - c_sigma_, 2.0 * generation_));
  const bool h_sigma = h_norm < (1.4 + 2.0 / (n_ + 1)) * chi_n_;
  p_c_ = (1 - c_c_) * p_c_ + (h_sigma ? std::sqrt(c_c_ * (2 - c_c_) * mu_eff_) : 0.0) * y_w;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < mu_; ++i) {
    const Eigen::VectorXd y = (x[order[i]] - old) / sigma_;
    rank_mu += weights_[i] * y * y.transpose();
  }
  const double delta = (h_sigma ? 0.0 : 1.0) * c_c_ * (2 - c_c_);
  C_ = (1 - c_1_ - c_mu_) * C_ + c_1_ * (p_c_ * p_c_.transpose() + delta * C_) + c_mu_ * rank_mu;
  sigma_ *= std::exp((c_sigma_ / d_sigma_) * (p_sigma_.norm() / chi_n_ - 1));
  C_ = 0.5 * (C_ + C_.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
  B_ = eig.eigenvectors();
  D_ = eig.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
}

bool Cmaes::converged(double tolerance) const {
  return sigma_ * D_.maxCoeff() < tolerance || D_.maxCoeff() > 1e7 * D_.minCoeff() || !std::isfinite(sigma_);
}

}  // namespace gaitsweep::search
