// gaitsweep eval (in gaitsweep-train): a trained policy played for some episodes, measured as runs.

#include <cstdio>
#include <map>
#include <memory>

#include "engine/cli/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/rl/learn/training_setup.hpp"

namespace gaitsweep::cli {
namespace {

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
    const engine::rl::TrainingSetup u = engine::rl::make_training_setup(
        id.at("task").get<std::string>(), id.at("algo").get<std::string>(),
        id.at("observation").get<std::string>(), id.at("action").get<std::string>(), settings);
    const nlohmann::json e = engine::rl::evaluate_policy(u, dir, id.at("seed").get<std::uint64_t>(),
                                                         o.episodes, o.trace_file, o.trace_every);
    engine::rl::print_evaluation(e);
    if (!o.json_file.empty()) engine::write_file(o.json_file, e.dump(2) + "\n");
    if (!o.trace_file.empty()) std::printf("wrote %s (the first episode)\n", o.trace_file.c_str());
  } catch (const nlohmann::json::exception& e) {
    throw engine::ConfigError(id_file.string() + " is no gaitsweep train.json: " + e.what());
  }
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_code) {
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
