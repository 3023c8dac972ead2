#pragma once
// Each subcommand registers itself on the app; its callback sets the exit code.

#include <CLI/CLI.hpp>

namespace gaitsweep::cli {

/// Exit codes: 0 success, 1 runtime failure, 2 bad input, 130 interrupted.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

void add_run_command(CLI::App& app, int& exit_code);

}  // namespace gaitsweep::cli
