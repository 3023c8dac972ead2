// gaitsweep train (in gaitsweep-train): reinforcement learning of an A1 policy (the seed's section III) with
// checkpoints that a killed training resumes from, its curves (curves.csv and the figures) and an evaluation
// of the result (rl/learn/training_setup.hpp).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"
#include "reports/training_curves.hpp"
#include "rl/a1_vector_env.hpp"
#include "rl/learn/ppo.hpp"
#include "rl/learn/sac.hpp"
#include "rl/learn/training_setup.hpp"

namespace gaitsweep::cli {
namespace {

struct TrainOptions {
  std::string task = "straight";
  std::string algo = "ppo";
  long long steps = 0;
  std::string out;
  int threads = 0;
  std::uint64_t seed = 0;
  int envs = 4;
  int checkpoint_every = 10;
  std::string observation;
  std::string action;
  std::vector<std::string> set;
  bool quiet = false;
  bool no_eval = false;
  int eval_episodes = 10;
};

// What a training folder is: everything but the step budget, which a resumed training may extend.
nlohmann::json identity(const TrainOptions& o, const rl::EnvConfig& env,
                        const std::map<std::string, rl::Setting>& settings) {
  nlohmann::json j;
  j["format"] = std::string(rl::kTrainFormat);
  j["task"] = o.task;
  j["algo"] = o.algo;
  j["observation"] = std::string(engine::name_of(env.observation));
  j["action"] = std::string(engine::name_of(env.action));
  j["seed"] = o.seed;
  j["envs"] = o.envs;
  j["checkpoint_every"] = o.checkpoint_every;
  j["set"] = nlohmann::json::object();
  for (const auto& [k, v] : settings) j["set"][k] = rl::setting_json(v);
  return j;
}

reports::CurvesRow curves_row(const rl::IterationStats& s) {
  reports::CurvesRow r{s.iteration, s.env_steps, s.episodes, s.reward_mean, s.length_mean, {}};
  for (const auto& d : s.diagnostics) r.diagnostics.push_back(d.second);
  return r;
}

// curves.csv holds exactly the iterations up to the checkpoint: rows a killed training wrote after its last
// checkpoint are dropped (the resumed training writes them again, the same).
// A file that lacks some of them (deleted, cut short, only its header) is named: those rows cannot be
// recomputed, and a resumed training would leave a hole in its curves without a word.
void truncate_curves(const std::filesystem::path& p, long iterations) {
  if (iterations == 0) {
    if (std::filesystem::exists(p)) std::filesystem::remove(p);
    return;
  }
  const std::string restore = "; the checkpoint is at iteration " + std::to_string(iterations) +
                              ": restore the file, or train again into another --out";
  if (!std::filesystem::exists(p)) throw engine::ConfigError(p.string() + " is missing" + restore);
  const reports::Curves c = reports::read_curves(p);
  std::string kept = reports::curves_header(c.diagnostic_names);
  long expected = 1;
  for (const reports::CurvesRow& r : c.rows) {
    if (r.iteration > iterations) break;
    if (r.iteration != expected)
      throw engine::ConfigError(p.string() + " has iteration " + std::to_string(r.iteration) + " where " +
                                std::to_string(expected) + " belongs" + restore);
    kept += reports::curves_line(r);
    ++expected;
  }
  if (expected <= iterations)
    throw engine::ConfigError(p.string() + " holds " + std::to_string(expected - 1) + " of the " +
                              std::to_string(iterations) + " iterations" + restore);
  engine::write_file(p, kept);
}

std::string gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  return buf;
}
std::string megabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", bytes / 1e6);
  return buf;
}

// A training that would not fit this machine's memory is refused before it allocates anything; one that
// holds more than a gigabyte says so.
void check_memory(const rl::TrainingMemory& m, const TrainOptions& o) {
  const double physical =
      static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  const std::string what = std::to_string(o.envs) + " environments x " + megabytes(rl::kEnvironmentBytes) +
                           " = " + gigabytes(m.environments) + ", and the " +
                           (o.algo == "sac" ? "replay" : "rollout") + " buffer " + gigabytes(m.buffer);
  if (physical > 0 && m.total() > 0.8 * physical)
    throw engine::ConfigError("--envs " + std::to_string(o.envs) + ": the training would hold about " +
                              gigabytes(m.total()) + " (" + what + "), more than 80 % of this machine's " +
                              gigabytes(physical) + "; use fewer --envs or a smaller n_steps / buffer_size");
  if (m.total() > 1e9 && !o.quiet)
    std::fprintf(stderr, "train: this training holds about %s of memory (%s)\n", gigabytes(m.total()).c_str(),
                 what.c_str());
}

// The folder's train.json: a training resumes only into a folder of the same training (the steps aside) and
// with a checkpoint of it; refused otherwise, naming what differs. Returns the identity, written with the
// steps.
nlohmann::json claim_identity(const TrainOptions& o, const rl::EnvConfig& env,
                              const std::map<std::string, rl::Setting>& settings,
                              const std::filesystem::path& dir) {
  const nlohmann::json id = identity(o, env, settings);
  const std::filesystem::path id_file = dir / "train.json";
  if (std::filesystem::exists(id_file)) {
    nlohmann::json before =
        engine::parse_json_input(engine::read_file(id_file, "train.json"), id_file.string());
    if (!before.is_object())
      throw engine::ConfigError(id_file.string() + " is no gaitsweep train.json (" +
                                std::string(before.type_name()) +
                                ", not an object); remove it, or use another --out");
    before.erase("steps");
    if (before != id)
      throw engine::ConfigError(id_file.string() + " holds another training (" + before.dump() +
                                "); use another --out, or the same options to resume");
  }
  nlohmann::json with_steps = id;
  with_steps["steps"] = o.steps;
  engine::write_file(id_file, with_steps.dump(2) + "\n");

  const std::filesystem::path checkpoint = dir / "checkpoint.pt";
  if (std::filesystem::exists(checkpoint)) {  // copied from another folder: refused, naming what differs
    const std::string trained = rl::checkpoint_identity(checkpoint);
    if (!trained.empty() && trained != id.dump())
      throw engine::ConfigError("checkpoint " + checkpoint.string() +
                                " belongs to another training; this one has (the checkpoint's): " +
                                engine::json_difference(id, nlohmann::json::parse(trained)));
  }
  return id;
}

// What an interrupted training keeps: the checkpoint's iteration, and which iterations a resume runs again.
std::string interrupted_checkpoint_text(const rl::TrainingInterrupted& e) {
  if (e.checkpointed == 0) return "no checkpoint yet, so a resume starts from the beginning";
  std::string text = "checkpoint.pt holds iteration " + std::to_string(e.checkpointed);
  if (e.iteration == e.checkpointed + 1)
    text += ", so iteration " + std::to_string(e.iteration) + " runs again";
  else if (e.iteration > e.checkpointed)
    text += ", so iterations " + std::to_string(e.checkpointed + 1) + "-" + std::to_string(e.iteration) +
            " run again";
  return text;
}

// After the training: the curves' figure and, unless --no-eval, the trained policy's evaluation (eval.json).
void finish_training(const TrainOptions& o, const rl::TrainingSetup& u, const std::filesystem::path& dir) {
  const std::filesystem::path curves = dir / "curves.csv";
  const bool sac = u.sac;
  const std::vector<reports::CurvesRow> rows = reports::read_curves(curves).rows;
  try {
    reports::render(reports::training_figure(rows, (sac ? "SAC" : "PPO") + std::string(", task ") + o.task),
                    dir / "curves");
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "train: no figures: %s\n", e.what());
  }
  if (!o.no_eval) {
    const nlohmann::json e = rl::evaluate_policy(u, dir, o.seed, o.eval_episodes, "", 1);
    engine::write_file(dir / "eval.json", e.dump(2) + "\n");
    std::printf("trained %ld iterations (%ld steps); the policy's ", rows.empty() ? 0 : rows.back().iteration,
                rows.empty() ? 0 : rows.back().env_steps);
    rl::print_evaluation(e);
  }
}

int train(const TrainOptions& o) {
  engine::require_output_folder(o.out, "--out");
  const std::map<std::string, rl::Setting> settings = rl::parse_settings(o.set);
  const rl::TrainingSetup u = rl::make_training_setup(o.task, o.algo, o.observation, o.action, settings);
  rl::require_envs_fit(u, o.envs);
  const rl::EnvConfig& env = u.env;
  const rl::PpoConfig& ppo = u.ppo;
  const rl::SacConfig& sac_config = u.sac_config;
  const bool sac = u.sac;

  check_memory(rl::training_memory(u, o.envs, o.steps), o);

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  engine::refuse_other_kind(dir, engine::FolderKind::training, "train");
  engine::refuse_foreign_files(dir, {".gaitsweep.lock", "train.json", "curves.csv", "checkpoint.pt",
                                     "curves.png", "curves.svg", "eval.json"});
  const engine::FolderLock lock(dir);
  const nlohmann::json id = claim_identity(o, env, settings, dir);
  const std::filesystem::path checkpoint = dir / "checkpoint.pt";
  const std::filesystem::path curves = dir / "curves.csv";
  const long done = rl::checkpoint_iteration(checkpoint);
  truncate_curves(curves, done);
  if (done > 0 && !o.quiet)
    std::fprintf(stderr, "train: resuming from the checkpoint of iteration %ld\n", done);

  const sim::A1Model model = sim::default_a1_model();
  rl::A1VectorEnv envs(model, env, o.envs, o.seed, o.threads);
  bool need_header = !std::filesystem::exists(curves);
  std::ofstream curves_out(curves, std::ios::app | std::ios::binary);
  const long per_iteration =
      sac ? static_cast<long>(sac_config.iteration_steps) * o.envs : static_cast<long>(ppo.n_steps);
  const long iterations = (o.steps + per_iteration - 1) / per_iteration;
  const auto t0 = std::chrono::steady_clock::now();
  long steps_at_start = -1;
  rl::TrainRun run;
  run.total_steps = o.steps;
  run.seed = o.seed;
  run.checkpoint_every = o.checkpoint_every;
  run.checkpoint = checkpoint;
  run.identity = id.dump();
  run.stop = &stop_requested();
  install_interrupt_handlers("stopping after the iteration running");
  run.on_iteration = [&](const rl::IterationStats& s) {
    if (need_header) {
      need_header = false;
      std::vector<std::string> names;
      for (const auto& d : s.diagnostics) names.push_back(d.first);
      curves_out << reports::curves_header(names);
    }
    curves_out << reports::curves_line(curves_row(s));
    curves_out.flush();
    if (!curves_out) throw engine::IoError("cannot append to " + curves.string());
    if (steps_at_start < 0) steps_at_start = s.env_steps - per_iteration;
    if (o.quiet) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = static_cast<double>(s.env_steps - steps_at_start) / std::max(wall, 1e-9);
    std::fprintf(stderr,
                 "train: iteration %ld/%ld, %ld steps, %.0f steps/s, reward %s, length %s, ETA %.0f s\n",
                 s.iteration, iterations, s.env_steps, rate,
                 s.reward_mean ? std::to_string(*s.reward_mean).c_str() : "-",
                 s.length_mean ? std::to_string(*s.length_mean).c_str() : "-",
                 static_cast<double>(std::max(0L, iterations * per_iteration - s.env_steps)) / rate);
  };
  try {
    if (done < iterations) {
      if (sac)
        (void)rl::train_sac(envs, sac_config, run);
      else
        (void)rl::train_ppo(envs, ppo, run);
    }
  } catch (const rl::TrainingInterrupted& e) {
    curves_out.close();
    std::fprintf(stderr, "train: interrupted after iteration %ld of %ld; %s. %s\n", e.iteration, iterations,
                 interrupted_checkpoint_text(e).c_str(),
                 "Run the same command again to resume (it continues as the uninterrupted training would)");
    return kExitInterrupted;
  }
  curves_out.close();

  finish_training(o, u, dir);
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd =
      app.add_subcommand("train", "Learn an A1 policy with PPO or SAC (the seed's section III), resumable");
  cmd->add_option(
         "--task", o->task,
         engine::accepted_names<rl::Task>(" | ") +
             ": straight is eq. 31 on flat ground with 37-D observations, rough eq. 39 on the box field "
             "with 73-D")
      ->capture_default_str();
  cmd->add_option("--algo", o->algo,
                  engine::accepted_names<rl::Algorithm>(" | ") + " (ppo: the seed's choice)")
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "policy steps over all environments")
      ->required()
      ->check(count_range(1LL << 40));
  cmd->add_option("--out", o->out, "the training folder (resumed when it holds this training)")->required();
  cmd->add_option("--threads", o->threads, "threads stepping the environments (0: all cores)")
      ->check(threads_range());
  cmd->add_option("--seed", o->seed, "weights, noise and episodes")->check(CLI::Range(0LL, (1LL << 62)));
  cmd->add_option("--envs", o->envs,
                  "environments stepped together (the result depends on it, not on --threads)")
      ->capture_default_str()
      ->check(count_range(1024));
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "iterations between checkpoints")
      ->capture_default_str()
      ->check(count_range(1000000));
  cmd->add_option("--observation", o->observation,
                  engine::accepted_names<rl::ObservationSpace>(" | ") + " (default: the task's)");
  cmd->add_option("--action", o->action,
                  engine::accepted_names<rl::ActionSpace>(" | ") + " (default: cartesian)");
  cmd->add_option("--set", o->set, "NAME=VALUE for a reward weight, a randomisation range or a PPO setting");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->add_flag("--no-eval", o->no_eval, "skip the evaluation");
  cmd->add_option(
         "--eval-episodes", o->eval_episodes,
         "held-out episodes the trained policy is played for, deterministic and stochastic (eval.json)")
      ->capture_default_str()
      ->check(count_range(100000));
  cmd->callback([o, &exit_code] { exit_code = train(*o); });
}

}  // namespace gaitsweep::cli
