#pragma once
// The multi-objective benchmark (`gaitsweep bench --suite search --space front-trot | front-bound |
// front-gallop`): the
// shipped front-trot preset as shipped (NSGA-II), and the same keys with random and Latin hypercube screens
// of as many points, over seeds; each front scored by the hypervolume of its validated points' fresh means
// (the preset's reference point), so a front the screen's luck lifted scores what it holds.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"

namespace gaitsweep::search {

/// The spaces: front-trot (the preset), front-bound and front-gallop (its keys for bound and for gallop,
/// whose runs are chaotic).
[[nodiscard]] std::vector<std::string> front_bench_space_names();
[[nodiscard]] bool is_front_bench_space(const std::string& name);

struct FrontBenchRow {
  std::string strategy;
  std::vector<double> hypervolume;         ///< per seed, of the validated front's fresh means
  std::vector<double> screen_hypervolume;  ///< per seed, of the same points' screen means
  std::vector<std::size_t> front_points;   ///< per seed: validated points whose status is front
  std::vector<std::uint64_t> runs;         ///< per seed: runs in the log
  double median = 0.0;                     ///< of hypervolume
};

struct FrontBenchResult {
  std::string space, description;
  std::vector<FrontBenchRow> rows;  ///< NSGA-II first
};

/// Runs every strategy whose name contains `filter` (all for empty) on `seeds` seeds, in out/SPACE/.
[[nodiscard]] FrontBenchResult run_front_bench(const sim::A1Model& model, const std::string& space, int seeds,
                                               int threads, const std::filesystem::path& out,
                                               const std::string& filter);

[[nodiscard]] nlohmann::json to_json(const FrontBenchResult& r);

}  // namespace gaitsweep::search
