#pragma once
// Each subcommand registers itself on the app; its callback sets the exit code.

#include <filesystem>
#include <optional>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::cli {

/// Exit codes: 0 success, 1 runtime failure, 2 bad input, 130 interrupted.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

/// Counts given on the command line are checked as signed numbers, so "-1" is refused instead of wrapping.
inline CLI::Range threads_range() {
  return CLI::Range(0, 4096);  // 0: all cores
}
inline CLI::Range count_range(long long max) {
  return CLI::Range(1LL, max);
}

/// Parses and runs the app: the subcommand's exit code, or 2 for bad input (CLI11's, ConfigError, ModelError:
/// every std::invalid_argument) and 1 for any other failure, each with its message on stderr.
int run_app(CLI::App& app, int argc, char** argv, const int& exit_code);

void add_run_command(CLI::App& app, int& exit_code);
void add_search_command(CLI::App& app, int& exit_code);
void add_merge_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_plot_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_tables_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, int& exit_code);
void add_envelope_command(CLI::App& app, int& exit_code);
void add_atlas_command(CLI::App& app, int& exit_code);
/// The learners' subcommand (gaitsweep-train, which links LibTorch) ...
void add_train_command(CLI::App& app, int& exit_code);
void add_eval_command(CLI::App& app, int& exit_code);
void add_rl_bench_command(CLI::App& app, int& exit_code);
/// ... and gaitsweep's `train` and `eval`, which hand their arguments to gaitsweep-train.
void add_train_forwarder(CLI::App& app, int& exit_code);
/// Runs gaitsweep-train (beside this executable) with these arguments in this process's place; throws
/// ConfigError when this build has none.
[[noreturn]] void run_learners(const std::vector<std::string>& args);

/// What a replay page shows above its view: gait, controller, terrain, duration and, with the run's result,
/// its outcome and speed.
nlohmann::json replay_meta(const engine::Scenario& s, const std::optional<engine::RunResult>& result);

/// front.md, front.csv, front.json and the figure of a finished multi-objective search folder, and its
/// fronts on stdout. Returns the exit code.
[[nodiscard]] int write_front_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec,
                                      bool quiet);
/// results.csv and summary.json of a finished search folder, and the per-gait table on stdout. Returns the
/// exit code: kExitFailure when some runs failed (their simulation blew up; each is recorded with its reason,
/// and the search is complete), as `run` does for its one run; else kExitOk.
[[nodiscard]] int write_search_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec,
                                       bool quiet);

}  // namespace gaitsweep::cli
