#include "rl/learn/sac.hpp"

#include <memory>
#include <numbers>
#include <optional>

#include "gaits/random.hpp"
#include "rl/a1_env.hpp"
#include "rl/learn/losses.hpp"
#include "rl/learn/policy.hpp"
#include "rl/learn/torch_support.hpp"
#include "rl/learn/train_loop.hpp"

namespace gaitsweep::rl {
namespace {

using namespace detail;

torch::nn::Sequential body(int in, const std::vector<int>& hidden) {
  torch::nn::Sequential s;
  int width = in;
  for (const int h : hidden) {
    s->push_back(torch::nn::Linear(width, h));
    s->push_back(torch::nn::ReLU());
    width = h;
  }
  return s;
}

// The squashed Gaussian policy: a ReLU trunk, then the mean and the log standard deviation (clamped to
// [-20, 2]) of the action before its tanh.
struct ActorImpl : torch::nn::Module {
  ActorImpl(int obs, int actions, const std::vector<int>& hidden)
      : trunk(register_module("trunk", body(obs, hidden))),
        mu(register_module("mu", torch::nn::Linear(hidden.back(), actions))),
        log_std(register_module("log_std", torch::nn::Linear(hidden.back(), actions))) {}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& o) {
    const torch::Tensor h = trunk->forward(o);
    return {mu->forward(h), log_std->forward(h).clamp(-20.0, 2.0)};
  }
  torch::nn::Sequential trunk;
  torch::nn::Linear mu, log_std;
};
TORCH_MODULE(Actor);

struct CriticImpl : torch::nn::Module {
  CriticImpl(int obs, int actions, const std::vector<int>& hidden)
      : q(register_module("q", mlp(obs + actions, hidden, 1, Activation::relu, 0.0))) {}
  torch::Tensor forward(const torch::Tensor& o, const torch::Tensor& a) {
    return q->forward(torch::cat({o, a}, 1)).squeeze(-1);
  }
  torch::nn::Sequential q;
};
TORCH_MODULE(Critic);

// A reparameterised draw a = tanh(mu + std eps) with eps from our stream, and its log-density (eq. 21 of
// Haarnoja et al. 2018: the Gaussian's, less sum log(1 - a^2)).
std::pair<torch::Tensor, torch::Tensor> sample(Actor& actor, const torch::Tensor& o, gaits::SplitMix64& rng) {
  const auto [mu, log_std] = actor->forward(o);
  RowMatrix eps(o.size(0), mu.size(1));
  for (long i = 0; i < eps.size(); ++i) eps.data()[i] = rl::standard_normal(rng);
  const torch::Tensor e = to_float(eps);
  const torch::Tensor a = torch::tanh(mu + torch::exp(log_std) * e);
  const torch::Tensor logp = (-0.5 * e * e - log_std - 0.5 * std::log(2.0 * std::numbers::pi)).sum(-1) -
                             torch::log(1.0 - a * a + 1e-6).sum(-1);
  return {a, logp};
}

void polyak(Critic& target, Critic& source, double tau) {
  torch::NoGradGuard no_grad;
  auto t = target->parameters();
  auto s = source->parameters();
  for (std::size_t i = 0; i < t.size(); ++i) t[i].mul_(1.0 - tau).add_(s[i], tau);
}

// The replay buffer: raw observations, actions, rewards and whether the episode terminated (a time limit is
// no termination: the next observation is then where the episode stopped, and its value is bootstrapped).
struct Replay {
  Replay(long capacity, int d, int a) : capacity(capacity), d(d), a(a) {}
  void add(const RowMatrix& o, const RowMatrix& actions, const Eigen::VectorXd& r, const RowMatrix& next,
           const std::vector<std::uint8_t>& terminated) {
    for (long i = 0; i < o.rows(); ++i) {
      if (static_cast<long>(rew.size()) < capacity) {
        obs.resize(obs.size() + static_cast<std::size_t>(d));
        nxt.resize(nxt.size() + static_cast<std::size_t>(d));
        act.resize(act.size() + static_cast<std::size_t>(a));
        rew.push_back(0);
        done.push_back(0);
      }
      const auto k = static_cast<std::size_t>(pos);
      for (int j = 0; j < d; ++j) {
        obs[k * static_cast<std::size_t>(d) + static_cast<std::size_t>(j)] = static_cast<float>(o(i, j));
        nxt[k * static_cast<std::size_t>(d) + static_cast<std::size_t>(j)] = static_cast<float>(next(i, j));
      }
      for (int j = 0; j < a; ++j)
        act[k * static_cast<std::size_t>(a) + static_cast<std::size_t>(j)] =
            static_cast<float>(actions(i, j));
      rew[k] = static_cast<float>(r[i]);
      done[k] = terminated[static_cast<std::size_t>(i)] ? 1.0f : 0.0f;
      pos = (pos + 1) % capacity;
    }
  }
  [[nodiscard]] long size() const { return static_cast<long>(rew.size()); }
  void save(torch::serialize::OutputArchive& ar) const {
    auto t = [](const std::vector<float>& v) {
      return torch::from_blob(const_cast<float*>(v.data()), {static_cast<long>(v.size())}, torch::kFloat32)
          .clone();
    };
    ar.write("replay_obs", t(obs));
    ar.write("replay_next", t(nxt));
    ar.write("replay_act", t(act));
    ar.write("replay_rew", t(rew));
    ar.write("replay_done", t(done));
    ar.write("replay_pos", torch::tensor({static_cast<std::int64_t>(pos)}, torch::kInt64));
  }
  void load(torch::serialize::InputArchive& ar) {
    auto v = [&](const char* key, std::vector<float>& out) {
      torch::Tensor t;
      ar.read(key, t);
      t = t.contiguous();
      out.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
    };
    v("replay_obs", obs);
    v("replay_next", nxt);
    v("replay_act", act);
    v("replay_rew", rew);
    v("replay_done", done);
    torch::Tensor p;
    ar.read("replay_pos", p);
    pos = static_cast<long>(p[0].item<std::int64_t>());
  }
  long capacity;
  int d, a;
  long pos = 0;
  std::vector<float> obs, nxt, act, rew, done;
};

struct Nets {
  Nets(int d, int a, const SacConfig& c)
      : actor(d, a, c.hidden),
        q1(d, a, c.hidden),
        q2(d, a, c.hidden),
        q1_target(d, a, c.hidden),
        q2_target(d, a, c.hidden),
        log_alpha(torch::full({1}, std::log(c.init_ent_coef)).requires_grad_(true)),
        actor_opt(actor->parameters(), torch::optim::AdamOptions(c.learning_rate)),
        critic_opt(critics(), torch::optim::AdamOptions(c.learning_rate)),
        alpha_opt(std::vector<torch::Tensor>{log_alpha}, torch::optim::AdamOptions(c.learning_rate)) {
    polyak(q1_target, q1, 1.0);
    polyak(q2_target, q2, 1.0);
  }
  std::vector<torch::Tensor> critics() {
    std::vector<torch::Tensor> p = q1->parameters();
    for (const torch::Tensor& t : q2->parameters()) p.push_back(t);
    return p;
  }
  void save(torch::serialize::OutputArchive& ar) {
    for (auto& [name, m] : modules()) {
      torch::serialize::OutputArchive sub;
      m->save(sub);
      ar.write(name, sub);
    }
    ar.write("log_alpha", log_alpha.detach());
    for (auto& [name, o] : optimizers()) write_optimizer(ar, name, *o);
  }
  void load(torch::serialize::InputArchive& ar) {
    for (auto& [name, m] : modules()) {
      torch::serialize::InputArchive sub;
      ar.read(name, sub);
      load_same_shapes(*m, sub);
    }
    torch::Tensor a;
    ar.read("log_alpha", a);
    torch::NoGradGuard no_grad;
    log_alpha.copy_(a);
    for (auto& [name, o] : optimizers()) read_optimizer(ar, name, *o);
  }
  std::vector<std::pair<std::string, torch::nn::Module*>> modules() {
    return {{"actor", actor.get()},
            {"q1", q1.get()},
            {"q2", q2.get()},
            {"q1_target", q1_target.get()},
            {"q2_target", q2_target.get()}};
  }
  std::vector<std::pair<std::string, torch::optim::Adam*>> optimizers() {
    return {{"actor_opt", &actor_opt}, {"critic_opt", &critic_opt}, {"alpha_opt", &alpha_opt}};
  }
  Actor actor;
  Critic q1, q2, q1_target, q2_target;
  torch::Tensor log_alpha;
  torch::optim::Adam actor_opt, critic_opt, alpha_opt;
};

void save_checkpoint(const std::filesystem::path& path, const SacConfig& c, Nets& nets,
                     const RunningNorm& norm, const Replay& replay, const Progress& p,
                     const rl::VectorEnv& envs) {
  torch::serialize::OutputArchive ar;
  nets.save(ar);
  write_hidden(ar, c.hidden);
  norm.save(ar);
  replay.save(ar);
  p.save(ar, envs);
  commit_archive(ar, path);
}

}  // namespace

namespace {

// The figures an iteration's gradient steps add up.
struct UpdateSums {
  double actor = 0, critic = 0, alpha = 0, entropy = 0;
  long updates = 0;
};

// One gradient step of SAC (Haarnoja et al., 2018) on a minibatch drawn from the replay buffer: the entropy
// coefficient towards the target entropy, the twin critics towards the soft Bellman target, the actor
// towards the soft value of its own actions, then the targets' Polyak average.
void gradient_step(const SacConfig& c, Nets& nets, const RunningNorm& norm, Replay& replay, int d, int a_dim,
                   double target_entropy, gaits::SplitMix64& rng, UpdateSums& sums) {
  RowMatrix bo(c.batch_size, d), bn(c.batch_size, d);
  torch::Tensor ba = torch::empty({c.batch_size, a_dim}), br = torch::empty({c.batch_size}),
                bd = torch::empty({c.batch_size});
  for (int b = 0; b < c.batch_size; ++b) {
    const auto k = static_cast<std::size_t>(rng.next() % static_cast<std::uint64_t>(replay.size()));
    for (int j = 0; j < d; ++j) {
      bo(b, j) = replay.obs[k * static_cast<std::size_t>(d) + static_cast<std::size_t>(j)];
      bn(b, j) = replay.nxt[k * static_cast<std::size_t>(d) + static_cast<std::size_t>(j)];
    }
    ba[b] = torch::from_blob(&replay.act[k * static_cast<std::size_t>(a_dim)], {a_dim}, torch::kFloat32);
    br[b] = replay.rew[k];
    bd[b] = replay.done[k];
  }
  const torch::Tensor o = norm.normalise(bo);
  const torch::Tensor o2 = norm.normalise(bn);
  // Entropy coefficient towards the target entropy.
  const auto [a_pi, logp_pi] = sample(nets.actor, o, rng);
  const torch::Tensor alpha_loss = -(nets.log_alpha * (logp_pi + target_entropy).detach()).mean();
  nets.alpha_opt.zero_grad();
  alpha_loss.backward();
  nets.alpha_opt.step();
  const torch::Tensor alpha = torch::exp(nets.log_alpha.detach());
  // Twin critics towards the soft Bellman target.
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const auto [a2, logp2] = sample(nets.actor, o2, rng);
    target = sac_soft_target(br, bd, c.gamma, nets.q1_target->forward(o2, a2),
                             nets.q2_target->forward(o2, a2), alpha, logp2);
  }
  const torch::Tensor critic_loss = 0.5 * (torch::mse_loss(nets.q1->forward(o, ba), target) +
                                           torch::mse_loss(nets.q2->forward(o, ba), target));
  nets.critic_opt.zero_grad();
  critic_loss.backward();
  nets.critic_opt.step();
  // The actor: the soft value of its own actions.
  const torch::Tensor q_pi = torch::min(nets.q1->forward(o, a_pi), nets.q2->forward(o, a_pi));
  const torch::Tensor actor_loss = (alpha * logp_pi - q_pi).mean();
  nets.actor_opt.zero_grad();
  actor_loss.backward();
  nets.actor_opt.step();
  polyak(nets.q1_target, nets.q1, c.tau);
  polyak(nets.q2_target, nets.q2, c.tau);
  sums.actor += actor_loss.item<double>();
  sums.critic += critic_loss.item<double>();
  sums.alpha += alpha.item<double>();
  sums.entropy += -logp_pi.mean().item<double>();
  ++sums.updates;
}

}  // namespace

IterationStats train_sac(rl::VectorEnv& envs, const SacConfig& c, const TrainRun& run) {
  validate(c);
  pin_threads();
  torch::manual_seed(run.seed);
  const int n = envs.size();
  const int d = envs.observation_size();
  const int a_dim = envs.action_size();
  Nets nets(d, a_dim, c);
  RunningNorm norm(d);
  Replay replay(std::min<long>(c.buffer_size, std::max<long>(run.total_steps, 1)), d, a_dim);
  const double target_entropy = -static_cast<double>(a_dim);
  auto load = [&](torch::serialize::InputArchive& ar) {
    load_naming(run.checkpoint, [&] {
      nets.load(ar);
      norm.load(ar);
      replay.load(ar);
    });
  };
  auto iterate = [&](RowMatrix& obs, rl::VecStep& vs, Progress& p, gaits::SplitMix64& rng) {
    UpdateSums sums;
    for (int step = 0; step < c.iteration_steps && p.env_steps < run.total_steps; ++step) {
      norm.update(obs);
      RowMatrix act(n, a_dim);
      if (p.env_steps < c.learning_starts) {
        for (long i = 0; i < act.size(); ++i) act.data()[i] = rng.uniform(-1.0, 1.0);
      } else {
        torch::NoGradGuard no_grad;
        act = to_rows(sample(nets.actor, norm.normalise(obs), rng).first);
      }
      const RowMatrix before = obs;
      envs.step(act, obs, vs);
      RowMatrix next = obs;
      for (int i = 0; i < n; ++i)
        if (vs.terminated[static_cast<std::size_t>(i)] || vs.truncated[static_cast<std::size_t>(i)])
          next.row(i) = vs.final_obs.row(i);
      replay.add(before, act, vs.reward, next, vs.terminated);
      p.env_steps += n;
      for (const rl::EpisodeEnd& e : vs.ended) {
        p.add(e);
        if (run.on_episode) run.on_episode(e);
      }
      if (p.env_steps < c.learning_starts || (step + 1) % c.train_freq != 0) continue;
      for (int g = 0; g < c.gradient_steps; ++g)
        gradient_step(c, nets, norm, replay, d, a_dim, target_entropy, rng, sums);
    }
    const double u = std::max<double>(1.0, static_cast<double>(sums.updates));
    return IterationFigures{
        .diagnostics = {{"actor_loss", sums.actor / u},
                        {"critic_loss", sums.critic / u},
                        {"ent_coef", sums.updates ? sums.alpha / u : std::exp(nets.log_alpha.item<double>())},
                        {"entropy", sums.entropy / u}}};
  };
  auto save = [&](const Progress& p) { save_checkpoint(run.checkpoint, c, nets, norm, replay, p, envs); };
  return train_loop(envs, run, load, iterate, save);
}

Policy load_sac_policy(const std::filesystem::path& checkpoint, int observation_size, int action_size,
                       std::optional<std::uint64_t> noise_seed) {
  pin_threads();
  torch::serialize::InputArchive ar = open_checkpoint(checkpoint);
  auto actor = std::make_shared<Actor>(observation_size, action_size, read_hidden(ar));
  auto norm = std::make_shared<RunningNorm>(observation_size);
  load_naming(checkpoint, [&] {
    torch::serialize::InputArchive sub;
    ar.read("actor", sub);
    load_same_shapes(**actor, sub);
    norm->load(ar);
  });
  std::shared_ptr<gaits::SplitMix64> rng;
  if (noise_seed) rng = std::make_shared<gaits::SplitMix64>(*noise_seed);
  return [actor, norm, rng](const Eigen::VectorXd& obs) {
    torch::NoGradGuard no_grad;
    const RowMatrix row = obs.transpose();
    auto [mu, log_std] = (*actor)->forward(norm->normalise(row));
    if (rng) {
      RowMatrix eps(1, mu.size(1));
      for (long i = 0; i < eps.size(); ++i) eps.data()[i] = rl::standard_normal(*rng);
      mu = mu + torch::exp(log_std) * to_float(eps);
    }
    return Eigen::VectorXd(to_rows(torch::tanh(mu)).row(0).transpose());
  };
}

}  // namespace gaitsweep::rl
