#pragma once
// gaitsweep replay: one run as a self-contained 3D page. The trace gives the base pose, joint angles,
// contacts, CPG states and attitude; the page recomputes every link pose from them with the model's own
// joint frames (reports/model_json.hpp) and checks itself against the simulated foot positions.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/trace_csv.hpp"
#include "sim/a1_model.hpp"
#include "sim/terrain.hpp"

namespace gaitsweep::reports {

struct ReplayOptions {
  std::string title = "gaitsweep replay";
  double fps = 50;                                 ///< frames per simulated second kept from the trace
  nlohmann::json meta = nlohmann::json::object();  ///< shown above the view (gait, controller, outcome, ...)
};

/// The page's data: model, terrain, frames (t, base pose, q, contacts, world feet, CPG r/theta, roll/pitch).
/// Throws ConfigError naming a column the trace lacks.
[[nodiscard]] nlohmann::json replay_data(const Trace& trace, const sim::A1Model& model,
                                         const sim::Terrain& terrain, const ReplayOptions& options);

/// Writes the page (through a temporary file); throws ConfigError when this build has no three.js.
void write_replay_page(const std::filesystem::path& out, const Trace& trace, const sim::A1Model& model,
                       const sim::Terrain& terrain, const ReplayOptions& options);

}  // namespace gaitsweep::reports
