// gaitsweep train (in gaitsweep-train): reinforcement learning of an A1 policy (the seed's section III) with
// checkpoints that a killed training resumes from, its curves (curves.csv and the figures) and an evaluation
// of the result.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "engine/cli/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"
#include "engine/rl/vec_env.hpp"
#include "engine/run_result_json.hpp"
#include "reports/training_curves.hpp"
#include "search/rl/ppo.hpp"
#include "search/rl/sac.hpp"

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
};

// "name=value" pairs, each name once.
std::map<std::string, double> parse_settings(const std::vector<std::string>& set) {
  std::map<std::string, double> out;
  for (const std::string& s : set) {
    const std::size_t eq = s.find('=');
    std::optional<double> v;
    if (eq != std::string::npos && eq > 0) {
      const std::optional<nlohmann::json> j = engine::try_parse_json(s.substr(eq + 1));
      if (j && j->is_number()) v = j->get<double>();
    }
    if (!v) throw engine::ConfigError("--set " + s + ": expected NAME=NUMBER");
    if (!out.emplace(s.substr(0, eq), *v).second)
      throw engine::ConfigError("--set " + s.substr(0, eq) + " is given twice");
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s.append(s.empty() ? "" : ", ").append(n);
  return s;
}

// What a training folder is: everything but the step budget, which a resumed training may extend.
nlohmann::json identity(const TrainOptions& o, const engine::rl::EnvConfig& env,
                        const std::map<std::string, double>& settings) {
  nlohmann::json j;
  j["format"] = "gaitsweep-train/1";
  j["task"] = o.task;
  j["algo"] = o.algo;
  j["observation"] = std::string(engine::rl::to_string(env.observation));
  j["action"] = std::string(engine::rl::to_string(env.action));
  j["seed"] = o.seed;
  j["envs"] = o.envs;
  j["checkpoint_every"] = o.checkpoint_every;
  j["set"] = nlohmann::json::object();
  for (const auto& [k, v] : settings) j["set"][k] = v;
  return j;
}

reports::CurvesRow curves_row(const search::rl::IterationStats& s) {
  reports::CurvesRow r{s.iteration, s.env_steps, s.episodes, s.reward_mean, s.length_mean, {}};
  for (const auto& d : s.diagnostics) r.diagnostics.push_back(d.second);
  return r;
}

// curves.csv holds exactly the iterations up to the checkpoint: rows a killed training wrote after its last
// checkpoint are dropped (the resumed training writes them again, the same).
void truncate_curves(const std::filesystem::path& p, long iterations) {
  if (!std::filesystem::exists(p)) return;
  if (iterations == 0) {
    std::filesystem::remove(p);
    return;
  }
  const reports::Curves c = reports::read_curves(p);
  std::string kept = reports::curves_header(c.diagnostic_names);
  for (const reports::CurvesRow& r : c.rows)
    if (r.iteration <= iterations) kept += reports::curves_line(r);
  engine::write_file(p, kept);
}

int train(const TrainOptions& o) {
  engine::require_output_folder(o.out, "--out");
  engine::rl::EnvConfig env = engine::rl::task_defaults(engine::rl::task_from_string(o.task));
  const bool sac = o.algo == "sac";
  if (o.algo != "ppo" && !sac)
    throw engine::ConfigError("--algo " + o.algo + " is unknown; accepted: ppo, sac");
  if (!o.observation.empty())
    env.observation = o.observation == "joints28" ? engine::rl::ObservationSpace::joints28
                      : o.observation == "full73"
                          ? engine::rl::ObservationSpace::full73
                          : throw engine::ConfigError("--observation " + o.observation +
                                                      " is unknown; accepted: joints28, full73");
  if (!o.action.empty()) env.action = engine::rl::action_space_from_string(o.action);
  const std::map<std::string, double> settings = parse_settings(o.set);
  search::rl::PpoConfig ppo;
  search::rl::SacConfig sac_config;
  const std::vector<std::string> env_names = engine::rl::env_field_names();
  for (const auto& [name, value] : settings) {
    if (std::find(env_names.begin(), env_names.end(), name) != env_names.end())
      engine::rl::set_env_field(env, name, value);
    else if (!(sac ? search::rl::set_sac_field(sac_config, name, value)
                   : search::rl::set_ppo_field(ppo, name, value)))
      throw engine::ConfigError("--set " + name + " is no field; accepted: " + joined(env_names) + ", " +
                                joined(sac ? search::rl::sac_field_names() : search::rl::ppo_field_names()));
  }
  engine::rl::validate(env);
  search::rl::validate(ppo);
  search::rl::validate(sac_config);

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  const engine::FolderLock lock(dir);
  const nlohmann::json id = identity(o, env, settings);
  const std::filesystem::path id_file = dir / "train.json";
  if (std::filesystem::exists(id_file)) {
    nlohmann::json before =
        engine::parse_json_input(engine::read_file(id_file, "train.json"), id_file.string());
    before.erase("steps");
    if (before != id)
      throw engine::ConfigError(id_file.string() + " holds another training (" + before.dump() +
                                "); use another --out, or the same options to resume");
  }
  nlohmann::json with_steps = id;
  with_steps["steps"] = o.steps;
  engine::write_file(id_file, with_steps.dump(2) + "\n");

  const std::filesystem::path checkpoint = dir / "checkpoint.pt";
  const std::filesystem::path curves = dir / "curves.csv";
  const long done =
      sac ? search::rl::sac_checkpoint_iteration(checkpoint) : search::rl::checkpoint_iteration(checkpoint);
  truncate_curves(curves, done);
  if (done > 0 && !o.quiet)
    std::fprintf(stderr, "train: resuming from the checkpoint of iteration %ld\n", done);

  const sim::A1Model model = sim::default_a1_model();
  engine::rl::VecEnv envs(model, env, o.envs, o.seed, o.threads);
  bool need_header = !std::filesystem::exists(curves);
  std::ofstream curves_out(curves, std::ios::app | std::ios::binary);
  const long per_iteration = static_cast<long>(sac ? sac_config.iteration_steps : ppo.n_steps) * o.envs;
  const long iterations = (o.steps + per_iteration - 1) / per_iteration;
  const auto t0 = std::chrono::steady_clock::now();
  long steps_at_start = -1;
  search::rl::TrainRun run;
  run.total_steps = o.steps;
  run.seed = o.seed;
  run.checkpoint_every = o.checkpoint_every;
  run.checkpoint = checkpoint;
  run.on_iteration = [&](const search::rl::IterationStats& s) {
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
  if (done < iterations) {
    if (sac)
      (void)search::rl::train_sac(envs, sac_config, run);
    else
      (void)search::rl::train_ppo(envs, ppo, run);
  }
  curves_out.close();

  const std::vector<reports::CurvesRow> rows = reports::read_curves(curves).rows;
  try {
    reports::render(reports::training_figure(rows, (sac ? "SAC" : "PPO") + std::string(", task ") + o.task),
                    dir / "curves");
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "train: no figures: %s\n", e.what());
  }
  if (!o.no_eval) {
    engine::rl::A1Env eval_env(model, env);
    const std::uint64_t eval_seed = gaits::derive_seed(o.seed, 0xE7A1);
    const engine::rl::EpisodeEnd e = sac ? search::rl::evaluate_sac(checkpoint, eval_env, eval_seed)
                                         : search::rl::evaluate_ppo(checkpoint, eval_env, eval_seed);
    nlohmann::json j;
    j["episode_seed"] = eval_seed;
    j["reward"] = e.reward;
    j["length"] = e.length;
    j["fell"] = e.fell;
    if (e.failure) j["failure"] = *e.failure;
    j["run"] = engine::to_json(e.metrics);
    engine::write_file(dir / "eval.json", j.dump(2) + "\n");
    std::printf(
        "trained %ld iterations (%ld steps); the policy's episode: reward %.3f over %ld steps%s, "
        "v_base %.3f m/s, CoT %s\n",
        rows.empty() ? 0 : rows.back().iteration, rows.empty() ? 0 : rows.back().env_steps, e.reward,
        e.length, e.fell ? " (fell)" : "", e.metrics.v_base,
        e.metrics.cot ? std::to_string(*e.metrics.cot).c_str() : "-");
  }
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd =
      app.add_subcommand("train", "Learn an A1 policy with PPO or SAC (the seed's section III), resumable");
  cmd->add_option("--task", o->task, "straight (eq. 31, flat, 28-D) or rough (eq. 39, box field, 73-D)")
      ->capture_default_str();
  cmd->add_option("--algo", o->algo, "ppo (the seed's choice) or sac")->capture_default_str();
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
  cmd->add_option("--observation", o->observation, "joints28 or full73 (default: the task's)");
  cmd->add_option("--action", o->action, "cartesian or joint (default cartesian)");
  cmd->add_option("--set", o->set, "NAME=VALUE for a reward weight, a randomisation range or a PPO setting");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->add_flag("--no-eval", o->no_eval, "skip the evaluation episode");
  cmd->callback([o, &exit_code] { exit_code = train(*o); });
}

}  // namespace gaitsweep::cli
