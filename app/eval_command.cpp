// gaitsweep eval (in gaitsweep-train): a trained policy played for some episodes, measured as runs.

#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "engine/file_io.hpp"
#include "rl/learn/training_setup.hpp"

namespace gaitsweep::cli {
namespace {

struct EvalOptions {
  std::string dir;
  int episodes = 10;
  std::string json_file;
  std::string trace_file;
  int trace_every = 1;
};

int eval(const EvalOptions& o) {
  const std::filesystem::path dir(o.dir);
  const rl::TrainingFolder folder = rl::read_training_folder(dir);
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  if (!o.trace_file.empty()) engine::require_output_file(o.trace_file, "--trace");
  const nlohmann::json e =
      rl::evaluate_policy(folder.setup, dir, folder.seed, o.episodes, o.trace_file, o.trace_every);
  // With --json -, standard output is the JSON alone; the summary goes to standard error.
  std::FILE* const text = o.json_file == "-" ? stderr : stdout;
  rl::print_evaluation(e, text);
  if (!o.json_file.empty()) engine::write_file(o.json_file, e.dump(2) + "\n");
  if (!o.trace_file.empty()) std::fprintf(text, "wrote %s (the first episode)\n", o.trace_file.c_str());
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_code) {
  auto e = std::make_shared<EvalOptions>();
  CLI::App* ev = app.add_subcommand("eval",
                                    "Play a trained policy, deterministic and stochastic: speed, CoT (eq. "
                                    "32, integrated and sampled), falls, reward terms");
  ev->add_option("dir", e->dir, "a gaitsweep train folder")->required();
  ev->add_option("--episodes", e->episodes, "episodes, each from its own seed")
      ->capture_default_str()
      ->check(count_range(100000));
  ev->add_option("--json", e->json_file,
                 "write the means and every episode as JSON (- for standard output; the summary then goes to "
                 "standard error)");
  ev->add_option("--trace", e->trace_file,
                 "the first episode's per-step trace (as gaitsweep run --trace; gaitsweep plot reads it)");
  ev->add_option("--trace-every", e->trace_every, "write every k-th simulation step")
      ->capture_default_str()
      ->check(count_range(1000000));
  ev->callback([e, &exit_code] { exit_code = eval(*e); });
}

}  // namespace gaitsweep::cli
