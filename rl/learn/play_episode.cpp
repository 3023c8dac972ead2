#include "rl/learn/policy.hpp"

namespace gaitsweep::rl {

PlayedEpisode play_episode(const Policy& policy, rl::A1Env& env, std::uint64_t episode_seed,
                           engine::TraceWriter* trace) {
  Eigen::VectorXd obs(env.observation_size());
  env.reset(episode_seed, obs, trace);
  PlayedEpisode out;
  while (true) {
    const rl::EnvStep s = env.step(policy(obs), obs);
    out.end.reward += s.reward;
    ++out.end.length;
    if (out.terms.empty())
      for (const auto& [name, v] : s.terms) out.terms.emplace_back(std::string(name), 0.0);
    for (std::size_t k = 0; k < s.terms.size(); ++k) out.terms[k].second += s.terms[k].second;
    if (s.terminated || s.truncated) {
      out.end.fell = s.terminated;
      out.end.failure = s.failure;
      break;
    }
  }
  out.end.metrics = env.metrics();
  return out;
}

}  // namespace gaitsweep::rl
