#pragma once
// The parts of gaitsweep._core, each in its own file; module.cpp joins them.

#include <string_view>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"

namespace gaitsweep::python {

void add_run_bindings(pybind11::module_& m);     ///< run, evaluate, presets (run_bindings.cpp)
void add_search_bindings(pybind11::module_& m);  ///< search (search_bindings.cpp)
void add_env_bindings(pybind11::module_& m);     ///< Env, VecEnv (env_bindings.cpp)

/// Refuses a thread count outside 0 (every core) .. 4096, as the CLI's --threads does (ValueError).
void require_threads(int threads);

/// A Python value as JSON, nested at most 64 levels, NumPy scalars read as numbers; ValueError naming `where`
/// (and the path inside the value) for what has no JSON form, a NaN or infinity, or a deeper nesting.
[[nodiscard]] nlohmann::json to_json(const pybind11::handle& value, std::string_view where);

/// The scenario of `gaitsweep.run(gait, params=..., **keywords)`: the keywords are read as the keys of a
/// scenario file (engine/scenario_json.hpp) on top of the preset `gait`; a keyword given as None keeps the
/// default. Raises ValueError (ConfigError) naming the keyword.
[[nodiscard]] engine::Scenario scenario_from(const std::string& gait, const pybind11::object& params,
                                             const pybind11::kwargs& keywords, std::string_view where);

}  // namespace gaitsweep::python
