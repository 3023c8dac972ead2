// gaitsweep bench --suite rl (run by gaitsweep-train): environment steps per second with the policy in the
// loop on one thread and on all, the time of one PPO update, and a learning check against a shipped
// expectation: after a fixed budget the straight task's policy walks forward without falling.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "gaits/random.hpp"
#include "rl/a1_vector_env.hpp"
#include "rl/learn/policy.hpp"
#include "rl/learn/ppo.hpp"

namespace gaitsweep::cli {
namespace {

// The learning check: the seed's recipe as gaitsweep train runs it by default (PPO with the seed's
// hyper-parameters, the framework's shared 256 x 256 network and one update per 4 096 samples, the straight
// task with w_e = 0.008, its 37-D observations and the energy sampled as the seed's authors did), seed 1,
// four environments, checkpoints every 10 iterations: exactly `gaitsweep train --seed 1 --steps N`, then its
// first evaluation episode (deterministic). Full: the seed's 1.5 M steps (N = 1 503 232, 367 iterations);
// measured here (2026-12, LibTorch 1.13.1, 13 min on 2 shared cores): no fall, 53.2 m forward (5.32 m/s).
// --quick: 75 iterations (N = 307 200, 159 s here beside a training): no fall, 34.5 m forward. With the 28-D
// observations of the seed's text they were 47.5 and 29.1 m. Each threshold is well below what it measured,
// a margin for another machine's rounding, and far above the 0.06 m a policy that has not learnt walks.
struct LearnCheck {
  long steps;
  double min_forward;  ///< [m] in the 10 s evaluation episode, without a fall
};
constexpr LearnCheck kLearnFull{367L * 4096, 40.0};
constexpr LearnCheck kLearnQuick{75L * 4096, 15.0};

struct RlBenchOptions {
  std::string suite = "rl";
  bool quick = false;
  bool no_learn = false;
  int threads = 0;
  std::string json_file;
  std::string out = "bench-rl";
};

struct Throughput {
  double env_steps_per_s = 0, update_s = 0;
};

Throughput measure(const sim::A1Model& model, int threads, bool quick, const std::filesystem::path& dir) {
  rl::A1VectorEnv envs(model, rl::task_defaults(rl::Task::straight), 4, 1, threads);
  rl::PpoConfig c;
  c.n_steps = 4 * (quick ? 256 : 1024);
  rl::TrainRun run;
  run.total_steps = 2L * c.n_steps;
  run.seed = 1;
  run.checkpoint = dir / ("throughput-" + std::to_string(threads) + ".pt");
  std::filesystem::remove(run.checkpoint);
  Throughput t;
  run.on_iteration = [&](const rl::IterationStats& s) {  // the second iteration: caches warm
    t.env_steps_per_s = static_cast<double>(c.n_steps) / s.collect_seconds;
    t.update_s = s.update_seconds;
  };
  (void)rl::train_ppo(envs, c, run);
  std::filesystem::remove(run.checkpoint);  // a measurement's scratch, not a policy anyone asked for
  return t;
}

int rl_bench(const RlBenchOptions& o) {
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  engine::require_output_folder(o.out, "--out");
  std::filesystem::create_directories(o.out);
  const sim::A1Model model = sim::default_a1_model();
  const int all =
      o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const Throughput one = measure(model, 1, o.quick, o.out);
  const Throughput many = measure(model, all, o.quick, o.out);
  std::printf(
      "rl: %.0f env steps/s on 1 thread, %.0f on %d (x%.2f); a PPO update of 4 x %d samples "
      "(10 epochs of 128, shared 256 x 256 network) takes %.2f s\n",
      one.env_steps_per_s, many.env_steps_per_s, all, many.env_steps_per_s / one.env_steps_per_s,
      o.quick ? 256 : 1024, many.update_s);
  nlohmann::json j;
  j["env_steps_per_s_1"] = one.env_steps_per_s;
  j["env_steps_per_s_all"] = many.env_steps_per_s;
  j["threads"] = all;
  j["ppo_update_s"] = many.update_s;
  j["ppo_update_steps"] = 4 * (o.quick ? 256 : 1024);
  int code = kExitOk;
  if (!o.no_learn) {
    const LearnCheck check = o.quick ? kLearnQuick : kLearnFull;
    const long learn_steps = check.steps;
    const double min_forward = check.min_forward;
    const rl::EnvConfig straight = rl::task_defaults(rl::Task::straight);
    rl::A1VectorEnv envs(model, straight, 4, 1, all);
    rl::TrainRun run;
    run.total_steps = learn_steps;
    run.seed = 1;
    run.checkpoint_every = 10;  // as gaitsweep train: the check is `gaitsweep train --seed 1 --steps N`
    run.checkpoint = std::filesystem::path(o.out) / "learn.pt";
    std::filesystem::remove(run.checkpoint);
    run.on_iteration = [learn_steps](const rl::IterationStats& s) {
      if (s.iteration % 10 == 0)
        std::fprintf(stderr, "rl: learning check, %ld of %ld steps, reward %.2f\n", s.env_steps, learn_steps,
                     s.reward_mean.value_or(0.0));
    };
    const auto t0 = std::chrono::steady_clock::now();
    (void)rl::train_ppo(envs, rl::PpoConfig{}, run);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rl::A1Env env(model, straight);
    const rl::PlayedEpisode e =
        rl::play_episode(rl::load_ppo_policy(run.checkpoint, env.observation_size(), rl::kActionSize), env,
                         gaits::derive_seed(1, 0xE7A1));
    const bool pass = !e.end.fell && e.end.metrics.displacement_x >= min_forward;
    std::printf(
        "rl: learning check after %ld steps (%.0f s): %s, %.3f m forward in 10 s (expected >= %.2f m, "
        "no fall): %s\n",
        learn_steps, wall, e.end.fell ? "fell" : "no fall", e.end.metrics.displacement_x, min_forward,
        pass ? "pass" : "FAIL");
    j["learn_steps"] = learn_steps;
    j["learn_wall_s"] = wall;
    j["learn_forward_m"] = e.end.metrics.displacement_x;
    j["learn_fell"] = e.end.fell;
    j["learn_pass"] = pass;
    if (!pass) code = kExitFailure;
  }
  if (!o.json_file.empty()) engine::write_file(o.json_file, j.dump(2) + "\n");
  return code;
}

}  // namespace

void add_rl_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RlBenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "The reinforcement-learning benchmark (gaitsweep bench --suite rl)");
  cmd->add_option("--suite", o->suite, "rl")->check(CLI::IsMember({"rl"}));
  cmd->add_flag(
      "--quick", o->quick,
      "shorter throughput iterations and the short learning check (307 200 steps, about 2 minutes)");
  cmd->add_flag("--no-learn", o->no_learn,
                "skip the learning check (1.5 M steps, about 10 minutes on 2 cores; --quick: 2 minutes)");
  cmd->add_option("--threads", o->threads, "threads for the all-threads figures (default: all cores)")
      ->check(threads_range());
  cmd->add_option("--json", o->json_file, "write the figures and the check as JSON");
  cmd->add_option("--out", o->out, "folder for the benchmark's checkpoints")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = rl_bench(*o); });
}

}  // namespace gaitsweep::cli
