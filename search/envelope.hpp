#pragma once
// A gait's robustness envelope: for each gait and each disturbance, the level at which the fall rate over
// replicates crosses 50 %. A coarse grid of levels gives the curve and the bracket of the first crossing
// from the easy end; bisection then halves the bracket, each level run on the same replicates (paired), so
// the threshold is known to bracket width / 2^bisections. Resumable: every level's result is a line of
// DIR/levels.jsonl, and a killed envelope re-runs at most the levels it was running.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/envelope_cell.hpp"
#include "engine/scenario.hpp"
#include "engine/scheduler.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

using engine::Disturbance;
using engine::DisturbanceRange;
using engine::EnvelopeCell;
using engine::LevelResult;

/// How long an envelope's runs must go on after the push ends (--vary push), so that a fall it causes is
/// seen before the run ends [s].
inline constexpr double kAfterPush = 0.5;

/// The range a disturbance runs over by default (friction: from 1 down to 0.05).
[[nodiscard]] DisturbanceRange default_range(Disturbance d);

/// The scenario of one replicate of one level: the base with the gait's preset, the disturbance set to
/// `level` (box-height also sets terrain = boxes), seed = base.seed + replicate (its own CPG start, box
/// field and payload placement), stop_on_fall on.
[[nodiscard]] engine::Scenario envelope_scenario(const engine::Scenario& base, const std::string& gait,
                                                 Disturbance d, double level, int replicate);

struct EnvelopeSpec {
  std::vector<std::string> gaits;  ///< presets
  std::vector<Disturbance> vary;
  std::vector<DisturbanceRange> ranges;  ///< per `vary` entry
  int replicates = 16;
  int grid = 5;           ///< coarse levels from easy to hard, ends included (>= 2)
  int bisections = 4;     ///< halvings of the bracket after the grid
  engine::Scenario base;  ///< duration, terrain, ... (its preset and params are replaced per gait)
};
/// Throws ConfigError naming the field: no gaits, an unknown preset, replicates < 1, grid < 2, ...
void validate(const EnvelopeSpec& spec);
/// The settings as JSON (DIR/envelope.json): a resumed envelope must have the same.
[[nodiscard]] nlohmann::json to_json(const EnvelopeSpec& spec);

struct EnvelopeResult {
  std::vector<EnvelopeCell> cells;  ///< gait-major, then vary
  long runs_simulated = 0;          ///< this invocation (resumed levels cost none)
  long levels_resumed = 0;
  /// "FILE:LINE: why" for levels.jsonl lines that are not this envelope's levels (edited, or of another
  /// type); their levels run again.
  std::vector<std::string> rejected;
};

/// The levels an earlier invocation finished, from the text of its levels.jsonl (`file` names it): each line
/// checked against `spec` field by field (gait, vary, level within the range, runs, falls, failed, v_mean),
/// keyed by gait, disturbance and level; a line that is not one of spec's levels is named in `rejected` as
/// "FILE:LINE: why" (its level runs again); a torn last line is dropped.
struct ResumedLevels {
  std::map<std::string, LevelResult> done;
  std::vector<std::string> rejected;
};
[[nodiscard]] ResumedLevels resumed_levels(std::string_view text, const EnvelopeSpec& spec,
                                           const std::string& file);

/// Runs (or resumes) the envelope in `dir` (created; locked while it runs). Throws ConfigError for a
/// folder of other settings, naming what differs.
[[nodiscard]] EnvelopeResult run_envelope(const EnvelopeSpec& spec, const sim::A1Model& model,
                                          engine::Scheduler& scheduler, const std::filesystem::path& dir);

}  // namespace gaitsweep::search
