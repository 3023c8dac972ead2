#pragma once
// One run: a scenario's controller walking the simulated A1, measured as the seed measures it.

#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "engine/trace.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::engine {

/// A Rollout (engine/rollout.hpp) of the scenario's CPG (engine/cpg_control.hpp) from start to finish: build
/// the world on the scenario's backend, settle 1 s, then each dt sense -> controller update -> clip -> apply
/// -> step -> measure, for scenario.duration seconds (or until eq. 18 fires, with stop_on_fall). Throws
/// ConfigError for an invalid scenario; a simulation that blows up is returned as status `failed` with its
/// reason. With a trace, every k-th step is written to it.
[[nodiscard]] RunResult run_scenario(const sim::A1Model& model, const Scenario& scenario,
                                     TraceWriter* trace = nullptr, class WorldCache* cache = nullptr);

}  // namespace gaitsweep::engine
