#include "rl/a1_vector_env.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace gaitsweep::rl {

A1VectorEnv::A1VectorEnv(const sim::A1Model& model, const EnvConfig& config, int num_envs, std::uint64_t seed,
                         int threads)
    : seed_(seed),
      episodes_(static_cast<std::size_t>(num_envs), 0),
      returns_(static_cast<std::size_t>(num_envs), 0.0),
      lengths_(static_cast<std::size_t>(num_envs), 0),
      threads_(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()),
      arena_(threads_) {
  if (num_envs < 1) throw std::invalid_argument("A1VectorEnv: at least one environment");
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<A1Env>(model, config));
}

A1VectorEnv::~A1VectorEnv() = default;

void A1VectorEnv::set_episodes_started(const std::vector<std::uint64_t>& e) {
  if (e.size() != episodes_.size())
    throw std::invalid_argument("A1VectorEnv: episode counters for another size");
  episodes_ = e;
}

void A1VectorEnv::reset_one(int i, Eigen::Ref<Eigen::VectorXd> obs) {
  const auto k = static_cast<std::size_t>(i);
  envs_[k]->reset(gaits::derive_seed(gaits::derive_seed(seed_, k), episodes_[k]++), obs);
  returns_[k] = 0.0;
  lengths_[k] = 0;
}

void A1VectorEnv::reset_all(RowMatrix& obs) {
  obs.resize(size(), observation_size());
  arena_.execute([&] {
    tbb::parallel_for(0, size(), [&](int i) {
      Eigen::VectorXd o(observation_size());
      reset_one(i, o);
      obs.row(i) = o.transpose();
    });
  });
}

void A1VectorEnv::step(const RowMatrix& actions, RowMatrix& obs, VecStep& out) {
  const int n = size();
  if (actions.rows() != n || actions.cols() != kActionSize)
    throw std::invalid_argument("A1VectorEnv::step: actions must be " + std::to_string(n) +
                                " x 12 (num_envs x 12); got " + std::to_string(actions.rows()) + " x " +
                                std::to_string(actions.cols()));
  for (Eigen::Index i = 0; i < actions.rows(); ++i)  // refused before any environment steps
    for (Eigen::Index j = 0; j < actions.cols(); ++j)
      if (!std::isfinite(actions(i, j)))
        throw std::invalid_argument("A1VectorEnv::step: actions[" + std::to_string(i) + ", " +
                                    std::to_string(j) +
                                    "] is not a number; expected finite values in [-1, 1]");
  obs.resize(n, observation_size());
  out.reward.setZero(n);
  out.terminated.assign(static_cast<std::size_t>(n), 0);
  out.truncated.assign(static_cast<std::size_t>(n), 0);
  out.final_obs.setZero(n, observation_size());
  std::vector<std::optional<EpisodeEnd>> ended(static_cast<std::size_t>(n));
  arena_.execute([&] {
    tbb::parallel_for(0, n, [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      Eigen::VectorXd o(observation_size());
      const EnvStep s = envs_[k]->step(actions.row(i).transpose(), o);
      out.reward[i] = s.reward;
      out.terminated[k] = s.terminated;
      out.truncated[k] = s.truncated;
      returns_[k] += s.reward;
      ++lengths_[k];
      if (s.terminated || s.truncated) {
        out.final_obs.row(i) = o.transpose();
        ended[k] = EpisodeEnd{i, returns_[k], lengths_[k], s.terminated, s.failure, envs_[k]->metrics()};
        reset_one(i, o);
      }
      obs.row(i) = o.transpose();
    });
  });
  out.ended.clear();
  for (auto& e : ended)
    if (e) out.ended.push_back(std::move(*e));
}

}  // namespace gaitsweep::rl
