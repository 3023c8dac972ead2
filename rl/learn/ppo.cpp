#include "rl/learn/ppo.hpp"

#include "rl/learn/advantage.hpp"
#include "rl/learn/losses.hpp"
#include "rl/learn/policy.hpp"
#include "rl/learn/torch_support.hpp"
#include "rl/learn/train_loop.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "gaits/random.hpp"

namespace gaitsweep::rl {
namespace {

using namespace detail;

// The Gaussian policy's mean and the value, from one shared tanh trunk with two linear heads or from two
// networks; log_std is a free parameter per action.
struct ActorCriticImpl : torch::nn::Module {
  ActorCriticImpl(int obs, int actions, const PpoConfig& c)
      : shared(c.net == NetArch::shared),
        log_std(register_parameter("log_std", torch::full({actions}, c.log_std_init))) {
    if (shared) {
      trunk = register_module("trunk", tanh_trunk(obs, c.hidden));
      pi = register_module("pi", torch::nn::Sequential(linear_head(c.hidden.back(), actions, 0.01)));
      vf = register_module("vf", torch::nn::Sequential(linear_head(c.hidden.back(), 1, 1.0)));
    } else {
      pi = register_module("pi", mlp(obs, c.hidden, actions, Activation::tanh, 0.01));
      vf = register_module("vf", mlp(obs, c.hidden, 1, Activation::tanh, 1.0));
    }
  }
  /// The actions' mean and the value of normalised observations.
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& o) {
    if (!shared) return {pi->forward(o), vf->forward(o).squeeze(-1)};
    const torch::Tensor h = trunk->forward(o);
    return {pi->forward(h), vf->forward(h).squeeze(-1)};
  }
  torch::Tensor mean(const torch::Tensor& o) { return pi->forward(shared ? trunk->forward(o) : o); }
  torch::Tensor value(const torch::Tensor& o) {
    return vf->forward(shared ? trunk->forward(o) : o).squeeze(-1);
  }
  bool shared;
  torch::nn::Sequential trunk{nullptr}, pi{nullptr}, vf{nullptr};
  torch::Tensor log_std;
};
TORCH_MODULE(ActorCritic);

// A quantity of the update that is no longer a number ends the training, naming where.
void require_finite(double v, const char* quantity, long iteration, int epoch) {
  if (!std::isfinite(v))
    throw TrainingDiverged("the training diverged at iteration " + std::to_string(iteration) + " (epoch " +
                           std::to_string(epoch + 1) + "): " + quantity + " = " + std::to_string(v) +
                           "; lower learning_rate or max_grad_norm, or raise batch_size");
}

torch::Tensor entropy(const torch::Tensor& log_std) {
  return (0.5 + 0.5 * std::log(2.0 * std::numbers::pi) + log_std).sum();
}

void save_checkpoint(const std::filesystem::path& path, const PpoConfig& c, ActorCritic& ac,
                     torch::optim::Adam& opt, const RunningNorm& norm, const Progress& p,
                     const rl::VectorEnv& envs) {
  torch::serialize::OutputArchive ar;
  ac->save(ar);
  write_optimizer(ar, "optimizer", opt);
  write_hidden(ar, c.hidden);
  ar.write("net", torch::tensor({static_cast<std::int64_t>(c.net)}, torch::kInt64));
  norm.save(ar);
  p.save(ar, envs);
  commit_archive(ar, path);
}

void load_networks(const std::filesystem::path& checkpoint, torch::serialize::InputArchive& ar,
                   ActorCritic& ac, RunningNorm& norm) {
  load_naming(checkpoint, [&] {
    load_same_shapes(*ac, ar);
    norm.load(ar);
  });
}

// The layout a checkpoint was written with (separate before the layout was recorded).
NetArch read_net(torch::serialize::InputArchive& ar) {
  torch::Tensor t;
  if (!ar.try_read("net", t)) return NetArch::separate;
  return t[0].item<std::int64_t>() == 0 ? NetArch::shared : NetArch::separate;
}

}  // namespace

// Declared in training.hpp: both learners write the same Progress.
long checkpoint_iteration(const std::filesystem::path& checkpoint) {
  if (!std::filesystem::exists(checkpoint)) return 0;
  torch::serialize::InputArchive ar = open_checkpoint(checkpoint);
  return Progress::load(ar).iteration;
}

std::string checkpoint_identity(const std::filesystem::path& checkpoint) {
  torch::serialize::InputArchive ar = open_checkpoint(checkpoint);
  return Progress::load(ar).identity;
}

namespace {

// One iteration's experience: n_steps / envs steps in every environment, [T, n, ...].
struct Rollouts {
  torch::Tensor obs, act, logp, val, rew, done;
};

// Collects n_steps / envs steps in every environment with the current stochastic policy (a time limit's
// reward bootstrapped with the value of where it stopped).
Rollouts collect(rl::VectorEnv& envs, const PpoConfig& c, const TrainRun& run, ActorCritic& ac,
                 RunningNorm& norm, RowMatrix& obs, rl::VecStep& vs, Progress& p, gaits::SplitMix64& rng) {
  const int n = envs.size();
  const int d = envs.observation_size();
  const int a_dim = envs.action_size();
  const long T = c.n_steps / n;
  Rollouts b{.obs = torch::empty({T, n, d}),
             .act = torch::empty({T, n, a_dim}),
             .logp = torch::empty({T, n}),
             .val = torch::empty({T, n}),
             .rew = torch::empty({T, n}),
             .done = torch::empty({T, n})};
  for (long t = 0; t < T; ++t) {
    norm.update(obs);
    const torch::Tensor o = norm.normalise(obs);
    torch::NoGradGuard no_grad;
    const auto [mean, value] = ac->forward(o);
    if (!torch::isfinite(mean).all().item<bool>())
      throw TrainingDiverged("the training diverged at iteration " + std::to_string(p.iteration + 1) +
                             ": the policy's mean action is not a number; lower learning_rate");
    RowMatrix eps(n, a_dim);
    for (long i = 0; i < eps.size(); ++i) eps.data()[i] = rl::standard_normal(rng);
    const torch::Tensor a = mean + torch::exp(ac->log_std) * to_float(eps);
    const torch::Tensor clipped = a.clamp(-1.0, 1.0).to(torch::kFloat64).contiguous();
    const RowMatrix act = to_rows(clipped);
    envs.step(act, obs, vs);
    Eigen::VectorXd r = vs.reward;
    bool any_truncated = false;
    for (int i = 0; i < n; ++i) any_truncated |= vs.truncated[static_cast<std::size_t>(i)] != 0;
    if (any_truncated) {  // a time limit is no end of the task: bootstrap with the value of where it
                          // stopped
      const torch::Tensor v_end = ac->value(norm.normalise(vs.final_obs)).to(torch::kFloat64).contiguous();
      for (int i = 0; i < n; ++i)
        if (vs.truncated[static_cast<std::size_t>(i)]) r[i] += c.gamma * v_end.data_ptr<double>()[i];
    }
    b.obs[t] = o;
    b.act[t] = a;
    b.logp[t] = gaussian_log_prob(a, mean, ac->log_std);
    b.val[t] = value;
    b.rew[t] = to_tensor(r).to(torch::kFloat32);
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      b.done[t][i] = (vs.terminated[k] || vs.truncated[k]) ? 1.0f : 0.0f;
    }
    for (const rl::EpisodeEnd& e : vs.ended) {
      p.add(e);
      if (run.on_episode) run.on_episode(e);
    }
  }
  return b;
}

// PPO's clipped-surrogate update (Schulman et al., 2017): GAE(lambda) from the value of where the
// iteration stopped, then epochs of minibatches in an order of our drawing; returns the diagnostics.
std::vector<std::pair<std::string, double>> update(const PpoConfig& c, ActorCritic& ac,
                                                   torch::optim::Adam& opt, RunningNorm& norm,
                                                   const Rollouts& b, const RowMatrix& obs, const Progress& p,
                                                   gaits::SplitMix64& rng) {
  const long M = b.obs.size(0) * b.obs.size(1);
  const long d = b.obs.size(2), a_dim = b.act.size(2);
  Eigen::VectorXd last_value;
  {
    torch::NoGradGuard no_grad;
    last_value = to_vector(ac->value(norm.normalise(obs)));
  }
  const Advantages estimate =
      gae(to_rows(b.rew), to_rows(b.val), to_rows(b.done), last_value, c.gamma, c.gae_lambda);
  const torch::Tensor f_obs = b.obs.view({M, d});
  const torch::Tensor f_act = b.act.view({M, a_dim});
  const torch::Tensor f_logp = b.logp.view({M});
  const torch::Tensor f_val = b.val.view({M});
  const torch::Tensor f_adv = to_float(estimate.advantage).view({M});
  const torch::Tensor f_ret = to_float(estimate.returns).view({M});

  // Epochs of minibatches in an order of our drawing.
  double pg_sum = 0, v_sum = 0, ent_sum = 0, kl_sum = 0, clip_sum = 0;
  long batches = 0;
  std::vector<std::int64_t> order(static_cast<std::size_t>(M));
  for (std::int64_t i = 0; i < M; ++i) order[static_cast<std::size_t>(i)] = i;
  bool kl_stop = false;
  for (int epoch = 0; epoch < c.n_epochs && !kl_stop; ++epoch) {
    for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.next() % (i + 1)]);
    const torch::Tensor perm = torch::tensor(order, torch::kInt64);
    for (long start = 0; start < M && !kl_stop; start += c.batch_size) {
      const torch::Tensor idx = perm.slice(0, start, std::min(M, start + c.batch_size));
      const torch::Tensor o = f_obs.index_select(0, idx);
      const torch::Tensor a = f_act.index_select(0, idx);
      torch::Tensor adv = f_adv.index_select(0, idx);
      if (adv.size(0) > 1) adv = (adv - adv.mean()) / (adv.std() + 1e-8);
      const auto [mean, v] = ac->forward(o);
      const torch::Tensor logp = gaussian_log_prob(a, mean, ac->log_std);
      const torch::Tensor ratio = torch::exp(logp - f_logp.index_select(0, idx));
      double kl = 0.0;  // the approximate KL divergence from the collecting policy
      {
        torch::NoGradGuard no_grad;
        kl = ((ratio - 1.0) - torch::log(ratio)).mean().item<double>();
      }
      kl_stop = c.target_kl > 0 && kl > 1.5 * c.target_kl;
      const torch::Tensor pg = ppo_policy_loss(ratio, adv, c.clip_range);
      const torch::Tensor v_old = f_val.index_select(0, idx);
      const torch::Tensor v_loss = ppo_value_loss(v, v_old, f_ret.index_select(0, idx), c.clip_range_vf);
      const torch::Tensor ent = entropy(ac->log_std);
      const torch::Tensor loss = pg - c.ent_coef * ent + c.vf_coef * v_loss;
      const long it = p.iteration + 1;
      require_finite(pg.item<double>(), "policy_loss", it, epoch);
      require_finite(v_loss.item<double>(), "value_loss", it, epoch);
      if (!kl_stop) {  // a minibatch that has moved too far is measured, not stepped
        opt.zero_grad();
        loss.backward();
        require_finite(torch::nn::utils::clip_grad_norm_(ac->parameters(), c.max_grad_norm), "gradient norm",
                       it, epoch);
        opt.step();
      }
      torch::NoGradGuard no_grad;
      pg_sum += pg.item<double>();
      v_sum += v_loss.item<double>();
      ent_sum += ent.item<double>();
      kl_sum += kl;
      clip_sum += (torch::abs(ratio - 1.0) > c.clip_range).to(torch::kFloat32).mean().item<double>();
      ++batches;
    }
  }
  for (const auto& w : ac->parameters())
    if (!torch::isfinite(w).all().item<bool>())
      require_finite(std::nan(""), "a weight", p.iteration + 1, c.n_epochs - 1);
  const double nb = static_cast<double>(batches);
  return {{"policy_loss", pg_sum / nb},     {"value_loss", v_sum / nb},
          {"entropy", ent_sum / nb},        {"approx_kl", kl_sum / nb},
          {"clip_fraction", clip_sum / nb}, {"std_mean", torch::exp(ac->log_std).mean().item<double>()}};
}

}  // namespace

IterationStats train_ppo(rl::VectorEnv& envs, const PpoConfig& c, const TrainRun& run) {
  validate(c);
  pin_threads();
  torch::manual_seed(run.seed);
  const int n = envs.size();
  if (c.n_steps % n != 0)
    throw engine::ConfigError("n_steps = " + std::to_string(c.n_steps) + " is not a multiple of the " +
                              std::to_string(n) + " environments; accepted: a multiple of " +
                              std::to_string(n));
  ActorCritic ac(envs.observation_size(), envs.action_size(), c);
  torch::optim::Adam opt(ac->parameters(), torch::optim::AdamOptions(c.learning_rate).eps(1e-5));
  RunningNorm norm(envs.observation_size());
  auto load = [&](torch::serialize::InputArchive& ar) {
    load_networks(run.checkpoint, ar, ac, norm);
    read_optimizer(ar, "optimizer", opt);
  };
  auto iterate = [&](RowMatrix& obs, rl::VecStep& vs, Progress& p, gaits::SplitMix64& rng) {
    const auto t_collect = std::chrono::steady_clock::now();
    const Rollouts b = collect(envs, c, run, ac, norm, obs, vs, p, rng);
    p.env_steps += c.n_steps / n * n;
    const auto t_update = std::chrono::steady_clock::now();
    IterationFigures f{.diagnostics = update(c, ac, opt, norm, b, obs, p, rng)};
    f.collect_seconds = std::chrono::duration<double>(t_update - t_collect).count();
    f.update_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_update).count();
    return f;
  };
  auto save = [&](const Progress& p) { save_checkpoint(run.checkpoint, c, ac, opt, norm, p, envs); };
  return train_loop(envs, run, load, iterate, save);
}

Policy load_ppo_policy(const std::filesystem::path& checkpoint, int observation_size, int action_size,
                       std::optional<std::uint64_t> noise_seed) {
  pin_threads();
  torch::serialize::InputArchive ar = open_checkpoint(checkpoint);
  PpoConfig c;
  c.hidden = read_hidden(ar);
  c.net = read_net(ar);
  auto ac = std::make_shared<ActorCritic>(observation_size, action_size, c);
  auto norm = std::make_shared<RunningNorm>(observation_size);
  load_networks(checkpoint, ar, *ac, *norm);
  std::shared_ptr<gaits::SplitMix64> rng;
  if (noise_seed) rng = std::make_shared<gaits::SplitMix64>(*noise_seed);
  return [ac, norm, rng](const Eigen::VectorXd& obs) {
    torch::NoGradGuard no_grad;
    const RowMatrix row = obs.transpose();
    torch::Tensor a = (*ac)->mean(norm->normalise(row));
    if (rng) {  // the training's own sampling: mean + std eps, then clipped to the box
      RowMatrix eps(1, a.size(1));
      for (long i = 0; i < eps.size(); ++i) eps.data()[i] = rl::standard_normal(*rng);
      a = a + torch::exp((*ac)->log_std) * to_float(eps);
    }
    return Eigen::VectorXd(to_rows(a.clamp(-1.0, 1.0)).row(0).transpose());
  };
}

}  // namespace gaitsweep::rl
