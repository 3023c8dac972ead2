#pragma once
// What the learners' translation units share, on LibTorch (include it only from those: it costs 20-40 s of
// compilation per unit): one-thread pinning, MLPs, running observation statistics, and the pieces of a
// checkpoint every learner writes (progress, episode window, environment counters).

#include <torch/torch.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "rl/learn/training.hpp"
#include "rl/vector_env.hpp"

// OpenBLAS (under Torch's BLAS calls) keeps its own thread pool; pinned to one thread when it is the BLAS.
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace gaitsweep::rl::detail {

using rl::RowMatrix;

/// One intra-op thread for Torch and its BLAS: deterministic and, for these small networks, fastest.
inline void pin_threads() {
  torch::set_num_threads(1);
  if (openblas_set_num_threads) openblas_set_num_threads(1);
}

enum class Activation { tanh, relu };

/// An MLP; with out_gain > 0 stable-baselines3's orthogonal initialisation (gain sqrt 2 inside, out_gain on
/// the last layer, zero biases), else Torch's default.
inline torch::nn::Sequential mlp(int in, const std::vector<int>& hidden, int out, Activation act,
                                 double out_gain) {
  torch::nn::Sequential s;
  int width = in;
  for (const int h : hidden) {
    s->push_back(torch::nn::Linear(width, h));
    if (act == Activation::tanh)
      s->push_back(torch::nn::Tanh());
    else
      s->push_back(torch::nn::ReLU());
    width = h;
  }
  s->push_back(torch::nn::Linear(width, out));
  if (out_gain <= 0) return s;
  const std::size_t layers = hidden.size() + 1;
  std::size_t k = 0;
  torch::NoGradGuard no_grad;
  for (const auto& m : s->children())
    if (auto* lin = m->as<torch::nn::Linear>()) {
      torch::nn::init::orthogonal_(lin->weight, ++k == layers ? out_gain : std::sqrt(2.0));
      torch::nn::init::zeros_(lin->bias);
    }
  return s;
}

/// A tanh trunk of the hidden widths with stable-baselines3's orthogonal initialisation (gain sqrt 2, zero
/// biases): a shared actor-critic's body.
inline torch::nn::Sequential tanh_trunk(int in, const std::vector<int>& hidden) {
  torch::nn::Sequential s;
  int width = in;
  torch::NoGradGuard no_grad;
  for (const int h : hidden) {
    torch::nn::Linear lin(width, h);
    torch::nn::init::orthogonal_(lin->weight, std::sqrt(2.0));
    torch::nn::init::zeros_(lin->bias);
    s->push_back(lin);
    s->push_back(torch::nn::Tanh());
    width = h;
  }
  return s;
}

/// A linear head, orthogonal with `gain` and a zero bias (0.01 for the policy, 1 for the value).
inline torch::nn::Linear linear_head(int in, int out, double gain) {
  torch::nn::Linear lin(in, out);
  torch::NoGradGuard no_grad;
  torch::nn::init::orthogonal_(lin->weight, gain);
  torch::nn::init::zeros_(lin->bias);
  return lin;
}

inline torch::Tensor to_tensor(const Eigen::VectorXd& v) {
  return torch::from_blob(const_cast<double*>(v.data()), {v.size()}, torch::kFloat64).clone();
}
inline Eigen::VectorXd to_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat64).contiguous();
  return Eigen::Map<const Eigen::VectorXd>(c.data_ptr<double>(), c.numel());
}
/// Rows of doubles as a float tensor (a copy).
inline torch::Tensor to_float(const RowMatrix& m) {
  return torch::from_blob(const_cast<double*>(m.data()), {m.rows(), m.cols()}, torch::kFloat64)
      .to(torch::kFloat32);
}
/// A float tensor's rows as doubles.
inline RowMatrix to_rows(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat64).contiguous();
  return Eigen::Map<const RowMatrix>(c.data_ptr<double>(), c.size(0), c.size(1));
}

/// Running mean and variance of the observations (Chan's parallel update, as stable-baselines3's
/// VecNormalize), and the observations they normalise, clipped to +-100 (the course framework's clip_obs).
struct RunningNorm {
  static constexpr double kClipObservation = 100.0;
  explicit RunningNorm(int d) : mean(Eigen::VectorXd::Zero(d)), var(Eigen::VectorXd::Ones(d)) {}
  void update(const RowMatrix& x) {
    const double n = static_cast<double>(x.rows());
    const Eigen::VectorXd m = x.colwise().mean().transpose();
    const Eigen::VectorXd v = (x.rowwise() - m.transpose()).array().square().colwise().sum().transpose() / n;
    const Eigen::VectorXd delta = m - mean;
    const double total = count + n;
    mean += delta * (n / total);
    var = (var * count + v * n + delta.cwiseProduct(delta) * (count * n / total)) / total;
    count = total;
  }
  [[nodiscard]] torch::Tensor normalise(const RowMatrix& x) const {
    const RowMatrix z =
        ((x.rowwise() - mean.transpose()).array().rowwise() / (var.array() + 1e-8).sqrt().transpose())
            .cwiseMax(-kClipObservation)
            .cwiseMin(kClipObservation);
    return to_float(z);
  }
  void save(torch::serialize::OutputArchive& ar) const {
    ar.write("norm_mean", to_tensor(mean));
    ar.write("norm_var", to_tensor(var));
    ar.write("norm_count", torch::tensor({count}, torch::kFloat64));
  }
  void load(torch::serialize::InputArchive& ar) {
    torch::Tensor t;
    ar.read("norm_mean", t);
    if (t.numel() != mean.size())
      throw engine::ConfigError("the checkpoint normalises observations of " + std::to_string(t.numel()) +
                                " values; this training observes " + std::to_string(mean.size()));
    mean = to_vector(t);
    ar.read("norm_var", t);
    var = to_vector(t);
    ar.read("norm_count", t);
    count = t[0].item<double>();
  }
  Eigen::VectorXd mean, var;
  double count = 1e-4;
};

/// Loads a network from a checkpoint and checks that every parameter and buffer kept the shape the network
/// was built with: LibTorch's Module::load replaces a tensor whatever its shape, and the mismatch would only
/// surface later as a raw error deep in a forward pass.
inline void load_same_shapes(torch::nn::Module& m, torch::serialize::InputArchive& ar) {
  auto shapes = [&m] {
    std::vector<std::pair<std::string, std::vector<std::int64_t>>> out;
    for (const auto& p : m.named_parameters(true)) out.emplace_back(p.key(), p.value().sizes().vec());
    for (const auto& b : m.named_buffers(true)) out.emplace_back(b.key(), b.value().sizes().vec());
    return out;
  };
  auto text = [](const std::vector<std::int64_t>& sizes) {
    std::string s;
    for (const std::int64_t n : sizes) s += (s.empty() ? "" : " x ") + std::to_string(n);
    return s.empty() ? std::string("a scalar") : s;
  };
  const auto before = shapes();
  m.load(ar);
  const auto after = shapes();
  for (std::size_t i = 0; i < before.size() && i < after.size(); ++i)
    if (before[i].second != after[i].second)
      throw engine::ConfigError("the checkpoint's " + before[i].first + " is " + text(after[i].second) +
                                "; this training's network has " + text(before[i].second) +
                                " (another observation size or hidden layers)");
}

/// Calls load(); a checkpoint that does not fit (ConfigError or LibTorch's error) is named with its path.
template <class Load>
void load_naming(const std::filesystem::path& checkpoint, Load load) {
  try {
    load();
  } catch (const std::invalid_argument& e) {
    throw engine::ConfigError("checkpoint " + checkpoint.string() +
                              " does not fit this training: " + e.what());
  } catch (const c10::Error& e) {
    throw engine::ConfigError("checkpoint " + checkpoint.string() +
                              " does not fit this training: " + e.what_without_backtrace());
  }
}

/// A training's progress: counters, its random stream, the last finished episodes.
struct Progress {
  long iteration = 0, env_steps = 0, episodes = 0;
  std::uint64_t rng_state = 0;
  std::deque<std::pair<double, long>> window;  // return, length
  std::string identity;  ///< the training's train.json (without steps) it belongs to; empty in older files

  void add(const rl::EpisodeEnd& e) {
    ++episodes;
    window.emplace_back(e.reward, e.length);
    if (window.size() > kEpisodeWindow) window.pop_front();
  }
  /// The stats' counters and episode means as of now.
  [[nodiscard]] IterationStats stats() const {
    IterationStats s;
    s.iteration = iteration;
    s.env_steps = env_steps;
    s.episodes = episodes;
    if (!window.empty()) {
      double r = 0, l = 0;
      for (const auto& [wr, wl] : window) {
        r += wr;
        l += static_cast<double>(wl);
      }
      s.reward_mean = r / static_cast<double>(window.size());
      s.length_mean = l / static_cast<double>(window.size());
    }
    return s;
  }
  void save(torch::serialize::OutputArchive& ar, const rl::VectorEnv& envs) const {
    ar.write("progress",
             torch::tensor({static_cast<std::int64_t>(iteration), static_cast<std::int64_t>(env_steps),
                            static_cast<std::int64_t>(episodes), static_cast<std::int64_t>(rng_state)},
                           torch::kInt64));
    std::vector<std::int64_t> started(envs.episodes_started().begin(), envs.episodes_started().end());
    ar.write("episodes_started", torch::tensor(started, torch::kInt64));
    std::vector<double> returns;
    std::vector<std::int64_t> lengths;
    for (const auto& [r, l] : window) {
      returns.push_back(r);
      lengths.push_back(l);
    }
    ar.write("window_return", torch::tensor(returns, torch::kFloat64));
    ar.write("window_length", torch::tensor(lengths, torch::kInt64));
    if (!identity.empty()) ar.write("identity", c10::IValue(identity));
  }
  static Progress load(torch::serialize::InputArchive& ar) {
    torch::Tensor t;
    ar.read("progress", t);
    Progress p;
    p.iteration = t[0].item<std::int64_t>();
    p.env_steps = t[1].item<std::int64_t>();
    p.episodes = t[2].item<std::int64_t>();
    p.rng_state = static_cast<std::uint64_t>(t[3].item<std::int64_t>());
    torch::Tensor r, l;
    ar.read("window_return", r);
    ar.read("window_length", l);
    for (std::int64_t i = 0; i < r.numel(); ++i)
      p.window.emplace_back(r[i].item<double>(), static_cast<long>(l[i].item<std::int64_t>()));
    c10::IValue id;
    if (ar.try_read("identity", id) && id.isString()) p.identity = id.toStringRef();
    return p;
  }
};

/// An iteration whose figures are not all numbers ends the training (TrainingDiverged, naming the
/// iteration and the figure) before its curves row is written: curves.csv never holds nan or inf.
inline void require_finite_stats(const IterationStats& s) {
  auto check = [&](const std::string& name, double v) {
    if (!std::isfinite(v))
      throw TrainingDiverged("the training diverged at iteration " + std::to_string(s.iteration) + ": " +
                             name + " = " + std::to_string(v) +
                             "; lower learning_rate or max_grad_norm, or raise batch_size");
  };
  if (s.reward_mean) check("the mean episode reward", *s.reward_mean);
  for (const auto& [name, v] : s.diagnostics) check(name, v);
}

/// A resumed checkpoint must belong to this training (its train.json); one copied from another folder is
/// refused, naming both.
inline void require_identity(const Progress& p, const TrainRun& run) {
  if (!p.identity.empty() && !run.identity.empty() && p.identity != run.identity)
    throw engine::ConfigError(
        "checkpoint " + run.checkpoint.string() +
        " belongs to another training; this one has (the checkpoint's): " +
        engine::json_difference(nlohmann::json::parse(run.identity), nlohmann::json::parse(p.identity)));
}

/// The environments' episode counters from a checkpoint.
inline void load_episodes_started(torch::serialize::InputArchive& ar, rl::VectorEnv& envs) {
  torch::Tensor started;
  ar.read("episodes_started", started);
  std::vector<std::uint64_t> e(static_cast<std::size_t>(started.numel()));
  for (std::size_t i = 0; i < e.size(); ++i)
    e[i] = static_cast<std::uint64_t>(started[static_cast<long>(i)].item<std::int64_t>());
  envs.set_episodes_started(e);
}

inline torch::serialize::InputArchive open_checkpoint(const std::filesystem::path& path) {
  engine::require_input_file(path, "checkpoint", engine::kMaxModelBytes);  // a regular file, bounded
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path.string());
  } catch (const c10::Error& e) {
    throw engine::ConfigError("checkpoint " + path.string() +
                              " cannot be read: " + e.what_without_backtrace());
  }
  return ar;
}

/// Writes the archive as every output is written (engine::write_file: beside `path`, checked, then renamed
/// into place, so a kill leaves the old checkpoint whole). A failed write (a full disk) is an IoError naming
/// the file and the system's reason, and leaves no temporary file.
inline void commit_archive(torch::serialize::OutputArchive& ar, const std::filesystem::path& path) {
  std::ostringstream bytes;
  try {
    ar.save_to(bytes);
  } catch (const c10::Error& e) {
    throw engine::IoError("cannot write '" + path.string() + "': " + e.what_without_backtrace());
  }
  engine::write_file(path, bytes.str());
}

// The prefix of parameter i of group g in save_adam's archive.
inline std::string adam_key(std::size_t g, std::size_t i) {
  std::string key("g");
  key += std::to_string(g);
  key += "_p";
  key += std::to_string(i);
  key += '_';
  return key;
}

/// Adam's state by parameter index (group g, parameter i: "g0_p3_step", "g0_p3_exp_avg", ...): LibTorch's own
/// Optimizer::save keys it by tensor address, so two identical trainings wrote different checkpoints. The
/// options are the config's and are not written. A parameter Adam has not stepped yet has no entries.
inline void save_adam(const torch::optim::Adam& opt, torch::serialize::OutputArchive& ar) {
  const auto& groups = opt.param_groups();
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t i = 0; i < groups[g].params().size(); ++i) {
      const auto it = opt.state().find(c10::guts::to_string(groups[g].params()[i].unsafeGetTensorImpl()));
      if (it == opt.state().end()) continue;
      const auto& st = static_cast<const torch::optim::AdamParamState&>(*it->second);
      const std::string key = adam_key(g, i);
      ar.write(key + "step", torch::tensor({st.step()}, torch::kInt64), true);
      ar.write(key + "exp_avg", st.exp_avg(), true);
      ar.write(key + "exp_avg_sq", st.exp_avg_sq(), true);
      if (st.max_exp_avg_sq().defined()) ar.write(key + "max_exp_avg_sq", st.max_exp_avg_sq(), true);
    }
}
/// Reads what save_adam wrote into `opt`, built over the same parameters.
inline void load_adam(torch::optim::Adam& opt, torch::serialize::InputArchive& ar) {
  auto& groups = opt.param_groups();
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t i = 0; i < groups[g].params().size(); ++i) {
      const std::string key = adam_key(g, i);
      torch::Tensor step, exp_avg, exp_avg_sq, max_exp_avg_sq;
      if (!ar.try_read(key + "step", step, true)) continue;
      ar.read(key + "exp_avg", exp_avg, true);
      ar.read(key + "exp_avg_sq", exp_avg_sq, true);
      auto st = std::make_unique<torch::optim::AdamParamState>();
      st->step(step.item<std::int64_t>());
      st->exp_avg(exp_avg);
      st->exp_avg_sq(exp_avg_sq);
      if (ar.try_read(key + "max_exp_avg_sq", max_exp_avg_sq, true)) st->max_exp_avg_sq(max_exp_avg_sq);
      opt.state()[c10::guts::to_string(groups[g].params()[i].unsafeGetTensorImpl())] = std::move(st);
    }
}
/// An optimizer's state into `ar` under `name` (save_adam's form), and back: a checkpoint written before
/// that form holds LibTorch's under the same name, read as such.
inline void write_optimizer(torch::serialize::OutputArchive& ar, const std::string& name,
                            const torch::optim::Adam& opt) {
  torch::serialize::OutputArchive sub;
  save_adam(opt, sub);
  ar.write(name + "_by_index", sub);
}
inline void read_optimizer(torch::serialize::InputArchive& ar, const std::string& name,
                           torch::optim::Adam& opt) {
  torch::serialize::InputArchive sub;
  if (ar.try_read(name + "_by_index", sub)) {
    load_adam(opt, sub);
    return;
  }
  ar.read(name, sub);
  opt.load(sub);
}

inline void write_hidden(torch::serialize::OutputArchive& ar, const std::vector<int>& hidden) {
  ar.write("hidden", torch::tensor(std::vector<std::int64_t>(hidden.begin(), hidden.end()), torch::kInt64));
}
inline std::vector<int> read_hidden(torch::serialize::InputArchive& ar) {
  torch::Tensor t;
  ar.read("hidden", t);
  std::vector<int> h;
  for (std::int64_t i = 0; i < t.numel(); ++i) h.push_back(static_cast<int>(t[i].item<std::int64_t>()));
  return h;
}

}  // namespace gaitsweep::rl::detail
