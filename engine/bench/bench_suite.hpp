#pragma once
// `gaitsweep bench` as functions: the throughput figures, their comparison with a baseline, and the
// side-by-side comparison of two physics backends. The command only parses and prints.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {

/// One throughput figure over repetitions (wall-clock: compare as ratios within one process).
struct BenchFigure {
  std::string name, unit;
  bool higher_is_better = true;
  std::vector<double> samples;
  [[nodiscard]] double median() const;
  [[nodiscard]] double min() const;
  [[nodiscard]] double max() const;
};

/// A pass/fail check of the bench (a figure against a baseline, a gait against its band).
struct BenchCheck {
  std::string suite, name, message;
  bool passed = true;
};

/// The throughput suite: standing and trot steps/s (300 and 50 iterations, with and without the early exit,
/// merged links), control overhead, controller update cost, runs/s on one and on `threads` threads.
[[nodiscard]] std::vector<BenchFigure> throughput_figures(const sim::A1Model& model, bool quick, int threads);

/// The figures as the JSON object of `bench --json` ({name: {median, min, max, unit, higher_is_better,
/// samples}}).
[[nodiscard]] nlohmann::json figures_json(const std::vector<BenchFigure>& figures);

/// A previous `bench --json` file, read for comparison: each figure's median and each gait check's value.
struct BenchBaseline {
  bool has_figures = false;      ///< the file has a "figures" object
  bool has_gait_checks = false;  ///< the file has a "gait_checks" array
  std::map<std::string, double> figure_medians;
  std::vector<std::pair<std::string, double>> gait_values;  ///< (name, value), entries without either skipped
};
/// Throws ConfigError naming `where` and the field when the file is no bench JSON object, when "figures" is
/// not an object or a figure's median not a number, or when "gait_checks" is not an array.
[[nodiscard]] BenchBaseline read_bench_baseline(const nlohmann::json& j, const std::string& where);

/// One check per figure that the baseline also has: a drop beyond `tolerance` (a fraction) fails.
[[nodiscard]] std::vector<BenchCheck> compare_with_baseline(const std::vector<BenchFigure>& figures,
                                                            const BenchBaseline& baseline, double tolerance);

/// The same model and trot scenario on the default backend and on `peer`: each figure the median of
/// `repetitions` taken in turns (1 with --quick, else 5).
struct BackendComparison {
  std::string peer, version;
  int repetitions = 0;
  double standing_steps_per_s = 0, trot_steps_per_s = 0;            ///< the peer
  double ours_standing_steps_per_s = 0, ours_trot_steps_per_s = 0;  ///< bullet
  double ours_merged_trot_steps_per_s = 0;                          ///< bullet, merge_fixed_links
  double trot_v_base = 0, ours_trot_v_base = 0;                     ///< [m/s]
  bool trot_fell = false;
};
[[nodiscard]] BackendComparison compare_backends(const sim::A1Model& model, sim::Backend peer, bool quick);
[[nodiscard]] nlohmann::json to_json(const BackendComparison& c);

}  // namespace gaitsweep::engine
