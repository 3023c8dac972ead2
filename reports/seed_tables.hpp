#pragma once
// The seed's result tables (I-IX) as data: which scenarios each column runs, which metric each row reads, and
// the numbers the seed published, so that every number of ours stands next to the seed's. Plus two tables the
// seed never made: attitude VMC on the box field, and all six gaits side by side.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "gaits/gait_params.hpp"

namespace gaitsweep::reports {

struct TableColumn {
  std::string label;
  std::string preset;
  std::optional<gaits::ControllerKind> controller;  ///< overrides the preset's
  bool heading = false;                             ///< heading VMC with psi_target
  double psi_target = 0.0;
  double k_att = 0.0;
  engine::TerrainKind terrain = engine::TerrainKind::flat;
  double d_att = 0.0;     ///< attitude damper (our extension)
  double duration = 0.0;  ///< [s]; 0 = the table run's duration
};

struct TableRow {
  std::string label;  ///< as printed, with its unit
  std::string key;    ///< a result key, or omega_swing_pi / omega_stance_pi / froude / fell
  std::vector<std::optional<double>> seed;  ///< the seed's published value per column (empty: none)
};

struct SeedTable {
  std::string id;  ///< "I", "II", ..., "attitude", "gaits"
  std::string title;
  std::vector<TableColumn> columns;
  std::vector<TableRow> rows;
};

[[nodiscard]] std::vector<SeedTable> seed_tables();

/// The scenario of a column (flat ground unless stated, the preset's seed 0).
[[nodiscard]] engine::Scenario scenario_of(const TableColumn& c, double duration);

/// Our value of a row for a column's run.
[[nodiscard]] std::optional<double> table_value(const TableRow& row, const engine::RunResult& result,
                                                const engine::Scenario& scenario);

/// results[t][c][k]: the result of replicate k of column c of table t.
using TableResults = std::vector<std::vector<std::vector<engine::RunResult>>>;

/// A cell over its replicates: the mean, the standard deviation of single runs and the interval
/// mean ± 2 sd in which a single run of ours falls (about 95 % of them).
struct CellStats {
  std::size_t n = 0;  ///< replicates where the value is defined
  double mean = 0, std_dev = 0, min = 0, max = 0;
  [[nodiscard]] double lo() const { return mean - 2 * std_dev; }
  [[nodiscard]] double hi() const { return mean + 2 * std_dev; }
  /// Whether a value lies outside mean ± 2 sd (a single run of the seed's that ours would rarely give).
  [[nodiscard]] bool outside(double v) const { return n > 0 && (v < lo() - 1e-12 || v > hi() + 1e-12); }
};
[[nodiscard]] CellStats cell_stats(const TableRow& row, const std::vector<engine::RunResult>& replicates,
                                   const engine::Scenario& scenario);

/// The scenario of replicate k of a column: an independent CPG start; on the box field also its own field.
[[nodiscard]] engine::Scenario replicate_of(const engine::Scenario& column, std::uint64_t k);

/// Markdown: per table, our mean (± sd with replicates), the seed's value and the relative difference for
/// every cell, marked ✗ where the seed's value lies outside our mean ± 2 sd.
[[nodiscard]] std::string tables_markdown(const std::vector<SeedTable>& tables, const TableResults& results,
                                          const std::vector<std::vector<engine::Scenario>>& scenarios);
/// Long format: table, column, row, ours (the mean), seed, rel_diff, ours_std, ours_min, ours_max,
/// replicates, seed_outside.
[[nodiscard]] std::string tables_csv(const std::vector<SeedTable>& tables, const TableResults& results,
                                     const std::vector<std::vector<engine::Scenario>>& scenarios);
[[nodiscard]] nlohmann::json tables_json(const std::vector<SeedTable>& tables, const TableResults& results,
                                         const std::vector<std::vector<engine::Scenario>>& scenarios);

}  // namespace gaitsweep::reports
