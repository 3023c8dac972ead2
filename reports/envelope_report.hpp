#pragma once
// A robustness envelope (search/envelope.hpp) as a user reads it: the 50 % fall-rate level of each gait
// under each disturbance (envelope.md and stdout), every level run with its Wilson interval (envelope.csv),
// and the fall rate against the level, one curve per gait and a panel per disturbance (envelope.png/.svg).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/records/envelope_cell.hpp"
#include "reports/figure.hpp"

namespace gaitsweep::reports {

/// "6.62 kg (6.5 to 6.75; ≈ 50 % from 6 to 7)": the bisection's threshold, its last bracket, and the levels
/// whose fall rate is not told from 50 % (Wilson 95 %); or "falls undisturbed (100 % at 0 kg)", or "holds to
/// 16 kg (38 %)".
[[nodiscard]] std::string threshold_text(const engine::EnvelopeCell& cell);
/// The gait x disturbance table of thresholds, as Markdown.
[[nodiscard]] std::string envelope_table(const std::vector<engine::EnvelopeCell>& cells);
/// Every level of every cell, easy to hard: gait, vary, level, runs, falls, failed, fall_rate, the Wilson
/// 95 % interval, v_mean.
[[nodiscard]] std::string envelope_csv(const std::vector<engine::EnvelopeCell>& cells);
[[nodiscard]] Figure envelope_figure(const std::vector<engine::EnvelopeCell>& cells);

/// envelope.md (the settings' summary line, the table, then each cell's levels), envelope.csv and the
/// figure, in `dir`.
void write_envelope_outputs(const std::filesystem::path& dir, const std::vector<engine::EnvelopeCell>& cells,
                            const std::string& settings_line);

}  // namespace gaitsweep::reports
