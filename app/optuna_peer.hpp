#pragma once
// The Optuna rows of `gaitsweep bench --suite search`: Optuna's TPE and CMA-ES samplers on the same space,
// truth and budget as gaitsweep's strategies, run through the Python module (python/gaitsweep/
// optuna_bench.py) in a child python3. Built in when the module is; skipped, with the reason, when it or
// Debian's python3-optuna is missing.

#include <filesystem>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "search/bench/peer_result.hpp"

namespace gaitsweep::cli {

/// The rows optuna_bench.py writes, read and checked (search/bench/peer_result.hpp), or why it could not run.
[[nodiscard]] std::variant<search::PeerResult, std::string> run_optuna_peer(
    const nlohmann::json& space, const nlohmann::json& truth, int seeds, int trials, int threads,
    const std::filesystem::path& scratch);

}  // namespace gaitsweep::cli
