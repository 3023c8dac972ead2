#include "rl/a1_env.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/fall_rules.hpp"
#include "rl/a1_vector_env.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::rl {
namespace {

const sim::A1Model& model() {
  static const sim::A1Model m = sim::parse_a1_model(sim::embedded_a1_urdf());
  return m;
}

// Holding the nominal feet, the robot stands: it does not fall, barely moves, pays only energy, and the
// ground carries its weight through the four feet (the contact forces of the 73-D observation).
TEST(A1Env, TheNominalActionStandsAndTheFeetCarryTheWeight) {
  EnvConfig c = task_defaults(Task::straight);
  c.observation = ObservationSpace::full73;
  c.observation_noise = 0.0;
  A1Env env(model(), c);
  Eigen::VectorXd obs(73);
  env.reset(7, obs);
  const double x0 = env.state().p_world_base.x();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(12);
  double late_reward = 0.0, fz = 0.0, fz_obs = 0.0;
  for (int k = 0; k < 200; ++k) {  // 2 s: the legs' springs (K_p 700 N/m) take the weight, then stay
    const EnvStep s = env.step(zero, obs);
    ASSERT_FALSE(s.terminated || s.truncated) << k;
    if (k < 150) continue;
    late_reward += s.reward;
    for (int leg = 0; leg < 4; ++leg) {
      fz += env.state().feet[leg].force_world.z() / 50;
      fz_obs += obs[61 + 3 * leg + 2] / 50;  // the base-frame forces of the observation
    }
  }
  EXPECT_NEAR(env.state().t, 2.0, 1e-9);
  EXPECT_LT(std::abs(env.state().p_world_base.x() - x0), 0.02);
  EXPECT_LT(std::abs(late_reward), 0.01);  // standing still: no progress, little energy
  EXPECT_NEAR(fz, model().total_mass() * 9.8, 0.02 * model().total_mass() * 9.8);
  EXPECT_NEAR(fz_obs, fz, 0.02 * fz);
  // Each foot sags under a quarter of the weight: 30 N over K_p 700 N/m is 4 cm below the 0.25 m target.
  EXPECT_NEAR(env.state().p_world_base.z(), 0.25 + 0.02 - 0.044, 0.015);
}

// Eq. 29's energy both ways on the same episode: sampled, r_e is dt times the power of the policy step's
// last simulation step (the seed's authors' reward); integral, the sum over its ten simulation steps. The
// episode's sampled energy holds each sample over its policy step, and estimates the integrated one.
TEST(A1Env, TheEnergyTermIsSampledAsTheSeedsAuthorsDidOrIntegrated) {
  EnvConfig c = task_defaults(Task::straight);
  c.observation_noise = 0.0;
  ASSERT_EQ(c.straight.energy, EnergyReward::sampled);  // the default
  EnvConfig integral = c;
  integral.straight.energy = EnergyReward::integral;
  A1Env a(model(), c), b(model(), integral);
  Eigen::VectorXd oa(a.observation_size()), ob(b.observation_size()), action(12);
  a.reset(3, oa);
  b.reset(3, ob);
  double r_e_sampled = 0, r_e_integral = 0, held = 0;
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < 12; ++i) action[i] = 0.5 * std::sin(0.3 * k + i);  // the legs move
    const EnvStep sa = a.step(action, oa), sb = b.step(action, ob);
    ASSERT_FALSE(sa.terminated || sb.terminated) << k;
    const sim::SimState& st = a.state();
    const double power = st.tau.cwiseProduct(st.qd).cwiseAbs().sum();
    EXPECT_DOUBLE_EQ(sa.terms[1].second, -power * 0.001) << k;
    EXPECT_EQ(oa, ob);  // the same dynamics: only the reward differs
    r_e_sampled += sa.terms[1].second;
    r_e_integral += sb.terms[1].second;
    held += power * 0.01;
  }
  EXPECT_NEAR(b.metrics().energy, -r_e_integral, 1e-9 * b.metrics().energy);
  EXPECT_DOUBLE_EQ(a.sampled_energy(), held);
  // About ten simulation steps' worth apart, the sample standing for the whole policy step.
  EXPECT_GT(r_e_integral / r_e_sampled, 5.0);
  EXPECT_LT(r_e_integral / r_e_sampled, 20.0);
}

// Observations are not clamped to the seed's bounds (the course framework never did): a joint velocity
// beyond +-21 rad/s reaches the policy as it is.
TEST(A1Env, ObservationsAreNotClampedToTheBounds) {
  EnvConfig c = task_defaults(Task::straight);
  c.observation_noise = 0.0;
  A1Env env(model(), c);
  Eigen::VectorXd obs(env.observation_size());
  env.reset(5, obs);
  const ObservationBounds bounds = observation_bounds(c.observation);
  bool outside = false;
  for (int k = 0; k < 100 && !outside; ++k) {
    Eigen::VectorXd action = Eigen::VectorXd::Constant(12, k % 2 ? 1.0 : -1.0);  // bang-bang: fast joints
    const EnvStep s = env.step(action, obs);
    if (s.terminated) break;
    for (int i = 0; i < obs.size(); ++i)
      outside |= obs[i] < bounds.lo[i] - 1e-9 || obs[i] > bounds.hi[i] + 1e-9;
    Eigen::VectorXd exact(obs.size());
    observe(env.state(), c.observation, exact);
    EXPECT_EQ(obs, exact) << k;
  }
  EXPECT_TRUE(outside) << "no observation left the seed's bounds";
}

// An episode ends truncated when its length is reached, and a step after its end is refused.
TEST(A1Env, AnEpisodeIsTruncatedAtItsLength) {
  EnvConfig c = task_defaults(Task::straight);
  c.episode_length = 0.2;
  A1Env env(model(), c);
  Eigen::VectorXd obs(env.observation_size());
  env.reset(1, obs);
  int steps = 0;
  EnvStep s;
  while (!(s = env.step(Eigen::VectorXd::Zero(12), obs)).truncated) ASSERT_LT(++steps, 100);
  EXPECT_EQ(steps + 1, 20);  // 0.2 s at 100 Hz
  EXPECT_FALSE(s.terminated);
  EXPECT_THROW((void)env.step(Eigen::VectorXd::Zero(12), obs), std::logic_error);
}

// Violent random joint targets on ice: episodes end by the framework's fall rule, exactly when it fires,
// and the step that ends them carries the fall penalty.
TEST(A1Env, AFallTerminatesWithThePenalty) {
  EnvConfig c = task_defaults(Task::straight);
  c.action = ActionSpace::joint;
  c.randomisation.friction_min = c.randomisation.friction_max = 0.05;
  A1Env env(model(), c);
  Eigen::VectorXd obs(env.observation_size());
  gaits::SplitMix64 g(3);
  int falls = 0;
  for (std::uint64_t episode = 0; episode < 4 && falls == 0; ++episode) {
    env.reset(episode, obs);
    for (int k = 0; k < 1000; ++k) {
      Eigen::VectorXd u(12);
      for (int i = 0; i < 12; ++i) u[i] = g.uniform(-1.0, 1.0);
      const EnvStep s = env.step(u, obs);
      ASSERT_EQ(s.terminated, engine::fallen_framework(env.state()));
      if (s.terminated) {
        ++falls;
        EXPECT_LT(s.reward, -c.straight.w_f + 0.1 + 1e-12);
        break;
      }
      EXPECT_GT(s.reward, -c.straight.w_f / 2);
      if (s.truncated) break;
    }
  }
  EXPECT_GT(falls, 0);
}

// The noise is the configured sigma, and an episode is the same for the same seed.
TEST(A1Env, NoiseHasItsSigmaAndAnEpisodeRepeatsForItsSeed) {
  EnvConfig quiet = task_defaults(Task::straight);
  quiet.observation_noise = 0.0;
  EnvConfig noisy = task_defaults(Task::straight);
  A1Env a(model(), quiet), b(model(), noisy), c(model(), noisy);
  Eigen::VectorXd oa(a.observation_size()), ob(oa.size()), oc(oa.size());
  a.reset(5, oa);
  b.reset(5, ob);
  c.reset(5, oc);
  EXPECT_EQ(ob, oc);
  double sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd u = Eigen::VectorXd::Constant(12, 0.2 * std::sin(0.3 * k));
    (void)a.step(u, oa);
    const EnvStep sb = b.step(u, ob);
    const EnvStep sc = c.step(u, oc);
    EXPECT_EQ(sb.reward, sc.reward);
    ASSERT_EQ(ob, oc);
    // The noise does not act on the simulation, only on what is observed (the quaternion is clipped at 1).
    EXPECT_EQ(a.state().q, b.state().q);
    for (int i = 0; i < 24; ++i, ++n) sum2 += (ob[i] - oa[i]) * (ob[i] - oa[i]);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.001);
}

// N environments on one or two threads: the same numbers, through truncations and resets.
TEST(A1VectorEnv, TheThreadCountChangesNothing) {
  EnvConfig c = task_defaults(Task::rough);
  c.episode_length = 0.3;
  A1VectorEnv one(model(), c, 3, 11, 1), two(model(), c, 3, 11, 2);
  RowMatrix o1, o2;
  one.reset_all(o1);
  two.reset_all(o2);
  ASSERT_EQ(o1.cols(), 73);
  EXPECT_EQ(o1, o2);
  VecStep s1, s2;
  gaits::SplitMix64 g(9);
  int ended = 0;
  for (int k = 0; k < 70; ++k) {
    RowMatrix a(3, 12);
    for (int i = 0; i < a.size(); ++i) a.data()[i] = g.uniform(-1.0, 1.0);
    one.step(a, o1, s1);
    two.step(a, o2, s2);
    ASSERT_EQ(o1, o2) << k;
    ASSERT_EQ(s1.reward, s2.reward) << k;
    ASSERT_EQ(s1.final_obs, s2.final_obs) << k;
    ASSERT_EQ(s1.ended.size(), s2.ended.size());
    for (std::size_t e = 0; e < s1.ended.size(); ++e) EXPECT_EQ(s1.ended[e].reward, s2.ended[e].reward);
    ended += static_cast<int>(s1.ended.size());
  }
  EXPECT_GE(ended, 6);  // every 30 steps at most, in each of three environments
  EXPECT_EQ(one.episodes_started(), two.episodes_started());
  // Different environments draw different episodes (friction, payload, box field).
  EXPECT_NE(one.env(0).scenario().ground_friction, one.env(1).scenario().ground_friction);
}

}  // namespace
}  // namespace gaitsweep::rl
