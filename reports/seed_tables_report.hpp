#pragma once
// `gaitsweep tables` as a function: runs the scenarios behind the seed's tables I-IX (and the two tables of
// ours) in parallel, traces the runs behind the seed's figures, and writes tables.md, tables.csv,
// tables.json, plots/ and traces/ into a folder.

#include <cstddef>
#include <filesystem>

#include "sim/a1_model.hpp"

namespace gaitsweep::reports {

struct TablesSummary {
  std::size_t runs = 0;         ///< table cells' runs
  std::size_t traced_runs = 0;  ///< runs behind the figures
  int threads = 0;
  std::size_t replicates = 1;  ///< per cell
};

/// Writes the folder; `duration` is each table run's simulated time [s]; every cell is measured over
/// `replicates` independent CPG starts (and box fields). Throws ConfigError for bad values,
/// std::runtime_error naming a file that cannot be written.
TablesSummary write_seed_tables_report(const sim::A1Model& model, const std::filesystem::path& out_dir,
                                       double duration, int threads, std::size_t replicates = 8);

}  // namespace gaitsweep::reports
