// The learners learn: GAE against hand-computed values, the loss pieces, and a tiny control task written
// here (a point mass pushed to the origin) that PPO and SAC each solve within a fixed budget (a training is
// the same every time for its seed: tests/app/train_test.cpp compares whole trainings byte for byte).

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "gaits/random.hpp"
#include "rl/learn/advantage.hpp"
#include "rl/learn/losses.hpp"
#include "rl/learn/ppo.hpp"
#include "rl/learn/sac.hpp"
#include "rl/learn/torch_support.hpp"
#include "rl/vector_env.hpp"
#include "test_support.hpp"

namespace gaitsweep::rl {
namespace {

using rl::RowMatrix;

// GAE by hand, gamma 0.5, lambda 0.5, one environment, three steps, values 1, 2, 3, last value 4:
//   delta_2 = 1 + 0.5 * 4 - 3 = 0          A_2 = 0
//   delta_1 = 1 + 0.5 * 3 - 2 = 0.5        A_1 = 0.5 + 0.25 * 0 = 0.5
//   delta_0 = 1 + 0.5 * 2 - 1 = 1          A_0 = 1 + 0.25 * 0.5 = 1.125
// and with the episode ending at step 1 (done_1 = 1): delta_1 = 1 - 2 = -1, A_1 = -1, A_0 = 1 + 0.25 * -1.
TEST(Gae, HandComputedCases) {
  RowMatrix r(3, 1), v(3, 1), done = RowMatrix::Zero(3, 1);
  r << 1, 1, 1;
  v << 1, 2, 3;
  Eigen::VectorXd last(1);
  last << 4;
  Advantages a = gae(r, v, done, last, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(a.advantage(2, 0), 0.0);
  EXPECT_DOUBLE_EQ(a.advantage(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(a.advantage(0, 0), 1.125);
  EXPECT_DOUBLE_EQ(a.returns(0, 0), 2.125);
  done(1, 0) = 1;
  a = gae(r, v, done, last, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(a.advantage(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(a.advantage(0, 0), 0.75);
  EXPECT_DOUBLE_EQ(a.advantage(2, 0), 0.0);  // after the cut: its own step only
  // lambda 1 is the discounted return minus the value; lambda 0 the one-step TD error.
  done.setZero();
  a = gae(r, v, done, last, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(a.returns(0, 0), 1 + 0.5 + 0.25 + 0.125 * 4);
  a = gae(r, v, done, last, 0.5, 0.0);
  EXPECT_DOUBLE_EQ(a.advantage(0, 0), 1.0);
}

TEST(Losses, ClippedSurrogateValueClippingAndTheSoftTarget) {
  const torch::Tensor ratio = torch::tensor({0.5, 1.0, 1.5}, torch::kFloat64);
  const torch::Tensor adv = torch::tensor({1.0, 1.0, 1.0}, torch::kFloat64);
  // min(rho A, clip(rho, 0.8, 1.2) A) = 0.5, 1.0, 1.2; the loss is minus their mean.
  EXPECT_NEAR(ppo_policy_loss(ratio, adv, 0.2).item<double>(), -(0.5 + 1.0 + 1.2) / 3, 1e-12);
  // A negative advantage: min(-0.5, -0.8) = -0.8, -1, min(-1.5, -1.2) = -1.5.
  EXPECT_NEAR(ppo_policy_loss(ratio, -adv, 0.2).item<double>(), (0.8 + 1.0 + 1.5) / 3, 1e-12);
  const torch::Tensor v = torch::tensor({3.0}, torch::kFloat64),
                      v_old = torch::tensor({1.0}, torch::kFloat64);
  const torch::Tensor ret = torch::tensor({0.0}, torch::kFloat64);
  EXPECT_NEAR(ppo_value_loss(v, v_old, ret, 0.5).item<double>(), 1.5 * 1.5, 1e-12);  // prediction 1.5
  EXPECT_NEAR(ppo_value_loss(v, v_old, ret, 0.0).item<double>(), 9.0, 1e-12);        // unclipped
  // r + gamma (1 - done) (min(Q1, Q2) - alpha log pi) = 1 + 0.9 (2 - 0.5 * -1) = 3.25; terminated: 1.
  const auto t = [](double x) { return torch::tensor({x}, torch::kFloat64); };
  EXPECT_NEAR(sac_soft_target(t(1), t(0), 0.9, t(2), t(3), t(0.5), t(-1)).item<double>(), 3.25, 1e-12);
  EXPECT_NEAR(sac_soft_target(t(1), t(1), 0.9, t(2), t(3), t(0.5), t(-1)).item<double>(), 1.0, 1e-12);
  // The Gaussian's log-density at its mean: -log(sigma) - log(2 pi)/2 per dimension.
  const torch::Tensor zero = torch::zeros({1, 2}, torch::kFloat64);
  const torch::Tensor log_std = torch::tensor({0.0, std::log(2.0)}, torch::kFloat64);
  EXPECT_NEAR(gaussian_log_prob(zero, zero, log_std).item<double>(), -std::log(2.0) - std::log(2 * M_PI),
              1e-12);
}

// A point mass on a line, pushed by the action (a force in [-1, 1]): x' = v, v' = 2 a, from x0 uniform in
// [-1, 1] at rest, 25 steps of 0.1 s, reward -x^2 per step. Doing nothing scores about -8; pushing to the
// origin and stopping there about -1.5.
class PointMass final : public rl::VectorEnv {
 public:
  explicit PointMass(int n) : x_(n), v_(n), t_(n), episodes_(static_cast<std::size_t>(n), 0), ret_(n) {}
  int size() const override { return static_cast<int>(x_.size()); }
  int observation_size() const override { return 2; }
  int action_size() const override { return 1; }
  void reset_all(RowMatrix& obs) override {
    obs.resize(size(), 2);
    for (int i = 0; i < size(); ++i) reset(i, obs);
  }
  void step(const RowMatrix& a, RowMatrix& obs, rl::VecStep& out) override {
    out.reward.setZero(size());
    out.terminated.assign(static_cast<std::size_t>(size()), 0);
    out.truncated.assign(static_cast<std::size_t>(size()), 0);
    out.final_obs.setZero(size(), 2);
    out.ended.clear();
    for (int i = 0; i < size(); ++i) {
      v_[i] += 0.2 * std::clamp(a(i, 0), -1.0, 1.0);
      x_[i] += 0.1 * v_[i];
      out.reward[i] = -x_[i] * x_[i];
      ret_[i] += out.reward[i];
      obs(i, 0) = x_[i];
      obs(i, 1) = v_[i];
      if (++t_[i] == 25) {
        out.truncated[static_cast<std::size_t>(i)] = 1;
        out.final_obs.row(i) = obs.row(i);
        rl::EpisodeEnd e;
        e.env = i;
        e.reward = ret_[i];
        e.length = 25;
        out.ended.push_back(e);
        reset(i, obs);
      }
    }
  }
  const std::vector<std::uint64_t>& episodes_started() const override { return episodes_; }
  void set_episodes_started(const std::vector<std::uint64_t>& e) override { episodes_ = e; }

 private:
  void reset(int i, RowMatrix& obs) {
    gaits::SplitMix64 g(
        gaits::derive_seed(static_cast<std::uint64_t>(i), episodes_[static_cast<std::size_t>(i)]++));
    x_[i] = g.uniform(-1.0, 1.0);
    v_[i] = 0.0;
    t_[i] = 0;
    ret_[i] = 0.0;
    obs(i, 0) = x_[i];
    obs(i, 1) = 0.0;
  }
  Eigen::VectorXd x_, v_;
  Eigen::VectorXi t_;
  std::vector<std::uint64_t> episodes_;
  Eigen::VectorXd ret_;
};

TrainRun run_in(const std::string& name, long steps) {
  TrainRun run;
  run.total_steps = steps;
  run.seed = 5;
  run.checkpoint_every = 1000000;
  run.checkpoint = gaitsweep::testing::scratch_dir("learners") / (name + ".pt");
  std::filesystem::remove(run.checkpoint);
  return run;
}

// A checkpoint written to a full disk (/dev/full) is an IoError naming the file and the cause, not an
// uncaught c10::Error (exit 134); one whose folder is gone leaves no temporary file.
TEST(Checkpoint, AFailedWriteNamesTheFileAndTheCause) {
  torch::serialize::OutputArchive ar;
  ar.write("w", torch::ones({256, 256}));
  try {
    detail::commit_archive(ar, "/dev/full");
    ADD_FAILURE() << "a checkpoint written to /dev/full";
  } catch (const engine::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '/dev/full'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  const std::filesystem::path d = testing::scratch_dir("checkpoint_write");
  EXPECT_THROW(detail::commit_archive(ar, d / "gone" / "checkpoint.pt"), engine::IoError);
  for (const auto& f : std::filesystem::directory_iterator(d))
    EXPECT_EQ(f.path().filename().string().find(".tmp-"), std::string::npos) << f.path();
  detail::commit_archive(ar, d / "checkpoint.pt");  // and where it can, it writes
  EXPECT_GT(std::filesystem::file_size(d / "checkpoint.pt"), 256u * 256u * 4u);
}

TEST(Learners, PpoPushesThePointMassHome) {
  PointMass env(4);
  PpoConfig c;
  c.n_steps = 1000;  // 250 in each of the 4 environments
  c.batch_size = 100;
  c.learning_rate = 1e-3;
  c.n_epochs = 10;
  const TrainRun run = run_in("ppo", 60000);
  const IterationStats first_seen = [&] {
    PointMass probe(4);
    return train_ppo(probe, c, run_in("ppo_probe", 1000));
  }();
  const IterationStats s = train_ppo(env, c, run);
  ASSERT_TRUE(first_seen.reward_mean && s.reward_mean);
  EXPECT_LT(*first_seen.reward_mean, -5.0);  // the untrained policy
  EXPECT_GT(*s.reward_mean, -2.5) << "PPO did not learn the point mass";
  std::printf("PPO: %.3f -> %.3f\n", *first_seen.reward_mean, *s.reward_mean);
}

// target_kl ends an update at the first minibatch that has moved too far from the collecting policy: a
// vanishing target leaves one gradient step per update, which does not learn the point mass; a target
// above what the updates reach changes nothing, to the last bit.
TEST(Learners, PpoTargetKlEndsTheUpdateEarly) {
  PpoConfig c;
  c.n_steps = 1000;
  c.batch_size = 100;
  c.learning_rate = 1e-3;
  const auto trained = [&](double target_kl, const std::string& name) {
    PointMass env(4);
    c.target_kl = target_kl;
    const IterationStats s = train_ppo(env, c, run_in(name, 20000));
    if (!s.reward_mean) throw std::logic_error("no episode ended");
    return *s.reward_mean;
  };
  const double none = trained(0.0, "ppo_kl_none");
  const double tiny = trained(1e-9, "ppo_kl_tiny");
  const double loose = trained(10.0, "ppo_kl_loose");
  EXPECT_GT(none, -3.0);
  EXPECT_LT(tiny, -5.0) << "target_kl did not stop the updates";
  EXPECT_EQ(loose, none);
  std::printf("PPO after 20 000 steps, target_kl 0 / 1e-9 / 10: %.3f / %.3f / %.3f\n", none, tiny, loose);
}

TEST(Learners, SacPushesThePointMassHome) {
  PointMass env(1);
  SacConfig c;
  c.hidden = {64, 64};
  c.batch_size = 64;
  c.learning_starts = 500;
  c.iteration_steps = 500;
  const IterationStats s = train_sac(env, c, run_in("sac", 8000));
  ASSERT_TRUE(s.reward_mean);
  EXPECT_GT(*s.reward_mean, -2.5) << "SAC did not learn the point mass";
  std::printf("SAC: %.3f\n", *s.reward_mean);
}

}  // namespace
}  // namespace gaitsweep::rl
