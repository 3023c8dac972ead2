#pragma once
// What a person reads of a multi-objective search (engine/records/front.hpp): per gait its validated front as
// a table (fresh means with intervals, each point's status), the same as CSV and JSON, and the figure of the
// first two objectives: the screen's feasible points as a cloud, the validated front over it.

#include <filesystem>
#include <string>

#include "engine/records/front.hpp"
#include "engine/records/search_outputs_spec.hpp"
#include "reports/figure.hpp"

namespace gaitsweep::reports {

/// Markdown: per gait a heading line (points validated, screened, feasible, hypervolume) and its table.
[[nodiscard]] std::string front_table(const engine::Front& f);
/// One row per validated point: gait, candidate, status, dominated_by, per objective the fresh mean, its
/// interval's half width and the screen's mean, the fresh runs and falls, the coordinates.
[[nodiscard]] std::string front_csv(const engine::Front& f);
/// The first two objectives against each other, one colour per gait.
[[nodiscard]] Figure front_figure(const engine::Front& f);
/// DIR/front.md, front.csv, front.json and front.png/.svg; and results.csv beside them, of the search's runs
/// (`outputs`: its dimensions and which lines of the log are its own).
void write_front_outputs(const std::filesystem::path& dir, const engine::Front& f,
                         const engine::SearchOutputsSpec& outputs);

}  // namespace gaitsweep::reports
