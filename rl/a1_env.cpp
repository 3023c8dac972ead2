#include "rl/a1_env.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/config_error.hpp"
#include "engine/fall_rules.hpp"

namespace gaitsweep::rl {
namespace {

// Streams of an episode's seed: the world's draws use the seed itself (as a run's do).
constexpr std::uint64_t kRandomisationStream = 101;
constexpr std::uint64_t kNoiseStream = 102;

const EnvConfig& validated(const EnvConfig& c) {
  validate(c);
  return c;
}

}  // namespace

double standard_normal(gaits::SplitMix64& g) {
  const double u1 = 1.0 - g.uniform01();  // (0, 1]
  const double u2 = g.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

engine::Scenario episode_scenario(const EnvConfig& c, std::uint64_t episode_seed) {
  engine::Scenario s;
  s.preset = "policy";
  s.terrain = c.randomisation.boxes ? engine::TerrainKind::boxes : engine::TerrainKind::flat;
  s.duration = c.episode_length;
  s.dt = c.dt;
  s.solver_iterations = c.solver_iterations;
  s.seed = episode_seed;
  gaits::SplitMix64 draw(gaits::derive_seed(episode_seed, kRandomisationStream));
  s.ground_friction = draw.uniform(c.randomisation.friction_min, c.randomisation.friction_max);
  s.payload_mass = c.randomisation.payload_max > 0 ? draw.uniform(0.0, c.randomisation.payload_max) : 0.0;
  return s;
}

A1Env::A1Env(const sim::A1Model& model, const EnvConfig& config)
    : model_(model),
      config_(validated(config)),
      observation_size_(rl::observation_size(config.observation)),
      cache_(1) {}

A1Env::~A1Env() = default;

const engine::Scenario& A1Env::scenario() const {
  if (!rollout_) throw std::logic_error("A1Env: no episode yet");
  return rollout_->scenario();
}

engine::RunResult A1Env::metrics() const {
  if (!rollout_) throw std::logic_error("A1Env: no episode yet");
  return rollout_->metrics();
}

const sim::SimState& A1Env::state() const {
  if (!rollout_) throw std::logic_error("A1Env: no episode yet");
  return rollout_->state();
}

void A1Env::observe_noisy(Eigen::Ref<Eigen::VectorXd> obs) {
  observe(rollout_->state(), config_.observation, obs);
  for (int i = 0; i < observation_size_; ++i) {
    const double noisy = obs[i] + config_.observation_noise * standard_normal(noise_);
    obs[i] = std::isfinite(noisy) ? noisy : 0.0;
  }
}

void A1Env::reset(std::uint64_t episode_seed, Eigen::Ref<Eigen::VectorXd> obs, engine::TraceWriter* trace) {
  rollout_.reset();
  auto policy = std::make_unique<PolicyControl>(config_.action, config_.gains);
  policy_ = policy.get();
  rollout_ = std::make_unique<engine::Rollout>(model_, episode_scenario(config_, episode_seed),
                                               std::move(policy), trace, &cache_);
  rollout_->start();
  noise_ = gaits::SplitMix64(gaits::derive_seed(episode_seed, kNoiseStream));
  sampled_energy_ = 0.0;
  ended_ = false;
  observe_noisy(obs);
}

EnvStep A1Env::step(const Eigen::Ref<const Eigen::VectorXd>& action, Eigen::Ref<Eigen::VectorXd> obs) {
  if (ended_ || !rollout_) throw std::logic_error("A1Env::step outside reset() .. the episode's end");
  if (action.size() != kActionSize)
    throw engine::ConfigError("action has " + std::to_string(action.size()) + " values; expected " +
                              std::to_string(kActionSize) + " (three per leg, FR FL RR RL, each in [-1, 1])");
  for (Eigen::Index i = 0; i < action.size(); ++i)
    if (!std::isfinite(action[i]))
      throw engine::ConfigError("action[" + std::to_string(i) + "] = " + std::to_string(action[i]) +
                                " is not a number; expected a finite value in [-1, 1]");
  EnvStep r;
  policy_->set_targets(action_targets(config_.action, action));
  const sim::SimState& st = rollout_->state();
  const Eigen::Vector3d p_before = st.p_world_base;
  double energy = 0.0, power = 0.0;  // [J] over the policy step, [W] on its last simulation step
  long steps = 0;
  for (int k = 0; k < config_.action_repeat && !rollout_->finished(); ++k, ++steps) {
    rollout_->step();
    power = (st.tau.cwiseProduct(st.qd)).cwiseAbs().sum();
    energy += power * config_.dt;
  }
  r.failure = rollout_->failure();
  if (!r.failure) sampled_energy_ += power * static_cast<double>(steps) * config_.dt;
  const bool fallen = r.failure.has_value() || engine::fallen_framework(st);
  r.terminated = fallen;
  r.truncated = !fallen && rollout_->finished();
  ended_ = r.terminated || r.truncated;

  const double elapsed = static_cast<double>(steps) * config_.dt;
  const Eigen::Vector3d dp =
      r.failure ? Eigen::Vector3d::Zero() : Eigen::Vector3d(st.p_world_base - p_before);
  const double r_f = fall_reward(fallen);
  if (config_.task == Task::straight) {
    const double r_b = progress_reward(p_before.x(), p_before.x() + dp.x(), config_.straight.v_max * elapsed);
    const double e = config_.straight.energy == EnergyReward::sampled ? power * config_.dt : energy;
    const double r_e = energy_reward(r.failure ? 0.0 : e);
    r.reward = straight_reward(config_.straight, r_b, r_e, r_f);
    r.terms = {{"r_b", r_b}, {"r_e", r_e}, {"r_f", r_f}};
  } else {
    const RoughWeights& w = config_.rough;
    const Eigen::Vector2d v_real =
        elapsed > 0 ? Eigen::Vector2d(dp.head<2>() / elapsed) : Eigen::Vector2d::Zero();
    const bool zero_command = w.v_cmd.norm() == 0.0;
    const double d_real = zero_command ? dp.head<2>().norm() : dp.head<2>().dot(w.v_cmd.normalized());
    const Eigen::Vector3d rpy = r.failure ? Eigen::Vector3d::Zero() : st.rpy;
    const double r_lv = direction_reward(projected_direction(v_real, w.v_cmd));
    const double r_adv = advancement_reward(d_real, w.v_cmd.norm() * elapsed, zero_command);
    const double r_bs = stabilisation_reward(v_real, w.v_cmd, roll_pitch_reward(rpy.x(), rpy.y()));
    const double r_hb = height_reward(r.failure ? 0.0 : st.p_world_base.z());
    r.reward = rough_reward(w, r_lv, r_adv, r_bs, r_hb, r_f);
    r.terms = {{"r_lv", r_lv}, {"r_adv", r_adv}, {"r_bs", r_bs}, {"r_hb", r_hb}, {"r_f", r_f}};
  }
  if (!std::isfinite(r.reward)) {
    r.reward = config_.task == Task::straight ? -config_.straight.w_f : -config_.rough.w_f;
    if (!r.failure) r.failure = "non-finite reward";
    r.terminated = true;
    r.truncated = false;
    ended_ = true;
  }
  if (r.failure)
    obs.setZero();
  else
    observe_noisy(obs);
  return r;
}

}  // namespace gaitsweep::rl
