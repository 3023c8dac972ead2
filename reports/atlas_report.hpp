#pragma once
// A gait atlas (search/atlas.hpp) as a user reads it: per speed band the cheapest gait with its interval and
// whether it is told from the runner-up, the speeds where the cheapest gait changes (atlas.md, report.html
// and stdout); every cell with its claim (atlas.csv) and the whole atlas as JSON (atlas.json); the cost of
// transport against speed, one curve per gait with its interval band and the presets as points
// (atlas.png/.svg).

#include <filesystem>
#include <string>

#include "engine/records/atlas_cell.hpp"
#include "reports/figure.hpp"

namespace gaitsweep::reports {

/// "1.42 ± 0.03 [1.36, 1.48]": a claim's CoT, its standard error and interval at the atlas's confidence.
[[nodiscard]] std::string cot_text(const engine::AtlasEstimate& e, double confidence);
/// The bands table, as Markdown: band, cheapest gait, its CoT, the runner-up, theirs, the difference with its
/// interval, whether it is separated, and the other gaits of the band.
[[nodiscard]] std::string atlas_bands_table(const engine::Atlas& atlas);
/// One line per switch: "walk → trot between 0.35 and 0.45 m/s (claims cross at 0.41 m/s); decided".
[[nodiscard]] std::string atlas_switches_text(const engine::Atlas& atlas);
/// With a check backend, every cell that holds: its claim beside the check's speed, CoT and falls, and
/// whether the engines agree (Markdown); empty without one.
[[nodiscard]] std::string atlas_check_table(const engine::Atlas& atlas);
/// The speed ramp (Markdown): per band the segment each schedule (the atlas's, then each gait's own) runs
/// while the command is at the band's centre, its CoT and falls; the whole ramp's CoT and falls last. Empty
/// without a ramp.
[[nodiscard]] std::string atlas_ramp_table(const engine::Atlas& atlas);
/// Every cell: gait, band, verdict, the chosen point and its coordinates, the claim's runs, falls, speed and
/// CoT with their standard errors and the CoT's interval, whether it is its band's cheapest, and the check
/// backend's falls, speed and CoT with whether the engines agree (empty without one).
[[nodiscard]] std::string atlas_csv(const engine::Atlas& atlas);
[[nodiscard]] Figure atlas_figure(const engine::Atlas& atlas);

/// atlas.md, report.html, atlas.csv, atlas.json and the figure, in `dir`.
void write_atlas_outputs(const std::filesystem::path& dir, const engine::Atlas& atlas,
                         const std::string& settings_line);

}  // namespace gaitsweep::reports
