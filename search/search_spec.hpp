#pragma once
// A search specification: a base scenario, the gaits to run it for, the dimensions to vary and how to sample
// them.
//
//   {"base": {"controller": "both", "duration": 10}, "gaits": ["trot", "pace"],
//    "dimensions": [{"name": "g_c", "min": 0.04, "max": 0.06, "step": 0.01}, {"name": "w", "values":
//    [0.8, 1.0]}], "sampler": "grid" | "random", "trials": 100, "seed": 0}

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"
#include "search/dimension.hpp"

namespace gaitsweep::search {

enum class SamplerKind { grid, random };

/// The most runs a specification may describe (10^12: about 30 000 core-years of 10 s runs); counted with
/// checked arithmetic before anything is allocated.
inline constexpr std::uint64_t kMaxSearchRuns = 1'000'000'000'000ull;

struct SearchSpec {
  std::string description;
  nlohmann::json base = nlohmann::json::object();  ///< scenario keys, applied on top of each gait's preset
  std::vector<std::string> gaits;                  ///< preset names ("trot", "pace/grid-best", ...)
  std::vector<Dimension> dimensions;
  SamplerKind sampler = SamplerKind::grid;
  std::uint64_t trials = 0;  ///< random sampler: points per gait
  std::uint64_t seed = 0;    ///< random sampler: seed of the draws

  /// Runs in the whole space: per gait the grid size (or trials), times the gait count; empty for a sampler
  /// that does not know in advance.
  [[nodiscard]] std::optional<std::uint64_t> total_runs() const;
  /// Runs per gait (a parsed spec is at most kMaxSearchRuns in all).
  [[nodiscard]] std::optional<std::uint64_t> runs_per_gait() const;
};

/// Parses and validates a specification; everything that can be checked before a run starts is checked here
/// (unknown keys, unknown parameters, empty ranges, bad steps, wrong types, values the validator rejects at
/// the corners of the space). Throws ConfigError naming `where` and the field.
[[nodiscard]] SearchSpec parse_search_spec(const nlohmann::json& j, const std::string& where);

/// The normalised specification (what search.json records and resume compares).
[[nodiscard]] nlohmann::json to_json(const SearchSpec& s);

/// The scenario of a gait with the base applied (before any dimension is set).
[[nodiscard]] engine::Scenario base_scenario(const SearchSpec& s, std::size_t gait_index);

/// Shipped specifications: "smoke", "seed-grid".
[[nodiscard]] std::vector<std::string> search_preset_names();
[[nodiscard]] nlohmann::json search_preset(
    const std::string& name);  ///< throws ConfigError for an unknown name

}  // namespace gaitsweep::search
