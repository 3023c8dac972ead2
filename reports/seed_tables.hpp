#pragma once
// The seed's result tables (I-IX) as data: which scenarios each column runs, which metric each row reads, and
// the numbers the seed published, so that every number of ours stands next to the seed's. Plus two tables the
// seed never made: attitude VMC on the box field, and all six gaits side by side.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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
[[nodiscard]] std::optional<double> table_value(const TableRow& row, const nlohmann::json& result,
                                                const engine::Scenario& scenario);

/// results[t][c]: the result JSON of column c of table t.
using TableResults = std::vector<std::vector<nlohmann::json>>;

/// Markdown: per table, our value, the seed's and the relative difference for every cell.
[[nodiscard]] std::string tables_markdown(const std::vector<SeedTable>& tables, const TableResults& results,
                                          const std::vector<std::vector<engine::Scenario>>& scenarios);
/// Long format: table, column, row, ours, seed, rel_diff.
[[nodiscard]] std::string tables_csv(const std::vector<SeedTable>& tables, const TableResults& results,
                                     const std::vector<std::vector<engine::Scenario>>& scenarios);
[[nodiscard]] nlohmann::json tables_json(const std::vector<SeedTable>& tables, const TableResults& results,
                                         const std::vector<std::vector<engine::Scenario>>& scenarios);

}  // namespace gaitsweep::reports
