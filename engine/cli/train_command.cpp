// gaitsweep train (in gaitsweep-train): reinforcement learning of an A1 policy (the seed's section III) with
// checkpoints that a killed training resumes from, its curves (curves.csv and the figures) and an evaluation
// of the result.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "engine/cli/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"
#include "engine/rl/vec_env.hpp"
#include "engine/run_result_json.hpp"
#include "reports/training_curves.hpp"
#include "search/rl/policy.hpp"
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

// What a training is made of: the environment and the learner's settings, from the options (train) or
// from a folder's train.json (eval).
struct Setup {
  engine::rl::EnvConfig env;
  search::rl::PpoConfig ppo;
  search::rl::SacConfig sac_config;
  bool sac = false;
};

Setup make_setup(const std::string& task, const std::string& algo, const std::string& observation,
                 const std::string& action, const std::map<std::string, double>& settings) {
  Setup u;
  u.env = engine::rl::task_defaults(engine::rl::task_from_string(task));
  u.sac = algo == "sac";
  if (algo != "ppo" && !u.sac)
    throw engine::ConfigError("--algo " + algo + " is unknown; accepted: ppo, sac");
  if (!observation.empty())
    u.env.observation = observation == "joints28" ? engine::rl::ObservationSpace::joints28
                        : observation == "full73"
                            ? engine::rl::ObservationSpace::full73
                            : throw engine::ConfigError("--observation " + observation +
                                                        " is unknown; accepted: joints28, full73");
  if (!action.empty()) u.env.action = engine::rl::action_space_from_string(action);
  const std::vector<std::string> env_names = engine::rl::env_field_names();
  for (const auto& [name, value] : settings) {
    if (std::find(env_names.begin(), env_names.end(), name) != env_names.end())
      engine::rl::set_env_field(u.env, name, value);
    else if (!(u.sac ? search::rl::set_sac_field(u.sac_config, name, value)
                     : search::rl::set_ppo_field(u.ppo, name, value)))
      throw engine::ConfigError(
          "--set " + name + " is no field; accepted: " + joined(env_names) + ", " +
          joined(u.sac ? search::rl::sac_field_names() : search::rl::ppo_field_names()));
  }
  engine::rl::validate(u.env);
  search::rl::validate(u.ppo);
  search::rl::validate(u.sac_config);
  return u;
}

double mean_of(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m += x;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

// The policy of a training folder played for `episodes` episodes (seeds from the training's seed), as JSON:
// means over the episodes (speed, CoT of eq. 32, reward and each of its terms), falls, and every episode.
nlohmann::json evaluate(const Setup& u, const std::filesystem::path& dir, std::uint64_t seed, int episodes,
                        const std::string& trace_path, int trace_every) {
  const sim::A1Model model = sim::default_a1_model();
  engine::rl::A1Env env(model, u.env);
  const std::filesystem::path checkpoint = dir / "checkpoint.pt";
  engine::require_input_file(checkpoint, "the training's checkpoint");
  const search::rl::Policy policy =
      u.sac ? search::rl::load_sac_policy(checkpoint, env.observation_size(), engine::rl::kActionSize)
            : search::rl::load_ppo_policy(checkpoint, env.observation_size(), engine::rl::kActionSize);
  nlohmann::json out, each = nlohmann::json::array();
  std::vector<double> reward, length, v_base, cot;
  std::map<std::string, std::vector<double>> terms;
  int falls = 0;
  for (int k = 0; k < episodes; ++k) {
    const std::uint64_t episode_seed = gaits::derive_seed(seed, 0xE7A1 + static_cast<std::uint64_t>(k));
    std::optional<engine::OutputFile> trace_out;
    std::unique_ptr<engine::TraceWriter> trace;
    if (k == 0 && !trace_path.empty()) {  // the first episode, as gaitsweep run --trace writes a run
      trace_out.emplace(trace_path);
      trace = std::make_unique<engine::TraceWriter>(trace_out->stream(), trace_every);
    }
    const search::rl::PlayedEpisode e = search::rl::play_episode(policy, env, episode_seed, trace.get());
    if (trace_out) trace_out->commit();
    nlohmann::json j;
    j["episode_seed"] = episode_seed;
    j["reward"] = e.end.reward;
    j["length"] = e.end.length;
    j["fell"] = e.end.fell;
    if (e.end.failure) j["failure"] = *e.end.failure;
    for (const auto& [name, v] : e.terms) {
      j["terms"][name] = v;
      terms[name].push_back(v);
    }
    j["run"] = engine::to_json(e.end.metrics);
    each.push_back(j);
    reward.push_back(e.end.reward);
    length.push_back(static_cast<double>(e.end.length));
    v_base.push_back(e.end.metrics.v_base);
    if (e.end.metrics.cot) cot.push_back(*e.end.metrics.cot);
    falls += e.end.fell ? 1 : 0;
  }
  out["episodes"] = episodes;
  out["falls"] = falls;
  out["mean"]["reward"] = mean_of(reward);
  out["mean"]["length"] = mean_of(length);
  out["mean"]["v_base"] = mean_of(v_base);
  out["mean"]["cot"] = cot.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean_of(cot));
  for (const auto& [name, v] : terms) out["mean"]["terms"][name] = mean_of(v);
  out["per_episode"] = each;
  return out;
}

void print_evaluation(const nlohmann::json& e) {
  const nlohmann::json& m = e["mean"];
  std::printf("%d episode(s): mean reward %.3f over %.1f steps, %d fell, v_base %.3f m/s, CoT %s\n",
              e["episodes"].get<int>(), m["reward"].get<double>(), m["length"].get<double>(),
              e["falls"].get<int>(), m["v_base"].get<double>(),
              m["cot"].is_null() ? "-" : std::to_string(m["cot"].get<double>()).c_str());
}

int train(const TrainOptions& o) {
  engine::require_output_folder(o.out, "--out");
  const std::map<std::string, double> settings = parse_settings(o.set);
  const Setup u = make_setup(o.task, o.algo, o.observation, o.action, settings);
  const engine::rl::EnvConfig& env = u.env;
  const search::rl::PpoConfig& ppo = u.ppo;
  const search::rl::SacConfig& sac_config = u.sac_config;
  const bool sac = u.sac;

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
  const long done = search::rl::checkpoint_iteration(checkpoint);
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
    const nlohmann::json e = evaluate(u, dir, o.seed, 1, "", 1);
    engine::write_file(dir / "eval.json", e.dump(2) + "\n");
    std::printf("trained %ld iterations (%ld steps); the policy's ", rows.empty() ? 0 : rows.back().iteration,
                rows.empty() ? 0 : rows.back().env_steps);
    print_evaluation(e);
  }
  return kExitOk;
}

}  // namespace

struct EvalOptions {
  std::string dir;
  int episodes = 5;
  std::string json_file;
  std::string trace_file;
  int trace_every = 1;
};

int eval(const EvalOptions& o) {
  const std::filesystem::path dir(o.dir);
  const std::filesystem::path id_file = dir / "train.json";
  engine::require_input_file(id_file, "the training folder's train.json");
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  if (!o.trace_file.empty()) engine::require_output_file(o.trace_file, "--trace");
  const nlohmann::json id =
      engine::parse_json_input(engine::read_file(id_file, "train.json"), id_file.string());
  std::map<std::string, double> settings;
  try {
    for (const auto& [k, v] : id.at("set").items()) settings[k] = v.get<double>();
    const Setup u =
        make_setup(id.at("task").get<std::string>(), id.at("algo").get<std::string>(),
                   id.at("observation").get<std::string>(), id.at("action").get<std::string>(), settings);
    const nlohmann::json e =
        evaluate(u, dir, id.at("seed").get<std::uint64_t>(), o.episodes, o.trace_file, o.trace_every);
    print_evaluation(e);
    if (!o.json_file.empty()) engine::write_file(o.json_file, e.dump(2) + "\n");
    if (!o.trace_file.empty()) std::printf("wrote %s (the first episode)\n", o.trace_file.c_str());
  } catch (const nlohmann::json::exception& e) {
    throw engine::ConfigError(id_file.string() + " is no gaitsweep train.json: " + e.what());
  }
  return kExitOk;
}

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

  auto e = std::make_shared<EvalOptions>();
  CLI::App* ev =
      app.add_subcommand("eval", "Play a trained policy: speed, CoT (eq. 32), falls, reward terms");
  ev->add_option("dir", e->dir, "a gaitsweep train folder")->required();
  ev->add_option("--episodes", e->episodes, "episodes, each from its own seed")
      ->capture_default_str()
      ->check(count_range(100000));
  ev->add_option("--json", e->json_file, "write the means and every episode as JSON");
  ev->add_option("--trace", e->trace_file,
                 "the first episode's per-step trace (as gaitsweep run --trace; gaitsweep plot reads it)");
  ev->add_option("--trace-every", e->trace_every, "write every k-th simulation step")
      ->capture_default_str()
      ->check(count_range(1000000));
  ev->callback([e, &exit_code] { exit_code = eval(*e); });
}

}  // namespace gaitsweep::cli
