#include "engine/bench/bench_suite.hpp"

#include <algorithm>
#include <cstdio>

#include "engine/bench/throughput.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/records/replicate_stats.hpp"

namespace gaitsweep::engine {

double BenchFigure::median() const {
  return engine::median(samples);
}
double BenchFigure::min() const {
  return *std::min_element(samples.begin(), samples.end());
}
double BenchFigure::max() const {
  return *std::max_element(samples.begin(), samples.end());
}

namespace {

// Before any timed run: one untimed trot per layout.
void warm_up(const sim::A1Model& model, const sim::SolverSettings& solver, double trot_seconds) {
  (void)trot_run_vs_replay(model, solver, trot_seconds);
  (void)trot_run_vs_replay(model, solver, trot_seconds, true);
}

}  // namespace

std::vector<BenchFigure> throughput_figures(const sim::A1Model& model, bool quick, int threads) {
  const int reps = quick ? 3 : 5;
  const int steps = quick ? 3000 : 10000;
  const double trot_seconds = quick ? 3.0 : 10.0;
  const int runs = 4 * threads;  // a whole number of runs per thread: no tail in the all-threads figure
  const double run_seconds = quick ? 2.0 : 3.0;
  sim::SolverSettings s300, s50, s300x, s50x;
  s50.iterations = 50;
  s300x.residual_threshold = 0;
  s50x.iterations = 50;
  s50x.residual_threshold = 0;
  std::vector<BenchFigure> figures;
  auto sample = [&](const std::string& name, const std::string& unit, bool higher_is_better, double value) {
    auto it =
        std::find_if(figures.begin(), figures.end(), [&](const BenchFigure& f) { return f.name == name; });
    if (it == figures.end())
      it = figures.insert(figures.end(), BenchFigure{name, unit, higher_is_better, {}});
    it->samples.push_back(value);
  };
  warm_up(model, s300, trot_seconds);
  for (int r = 0; r < reps; ++r) {
    sample("standing_steps_per_s_300", "steps/s", true, standing_steps_per_second(model, s300, steps));
    sample("standing_steps_per_s_50", "steps/s", true, standing_steps_per_second(model, s50, steps));
    sample("standing_steps_per_s_300_no_early_exit", "steps/s", true,
           standing_steps_per_second(model, s300x, steps / 5));
    sample("standing_steps_per_s_50_no_early_exit", "steps/s", true,
           standing_steps_per_second(model, s50x, steps / 5));
    sample("standing_steps_per_s_300_merged_links", "steps/s", true,
           standing_steps_per_second(model, s300, steps, true));
    const TrotTiming t = trot_run_vs_replay(model, s300, trot_seconds);
    sample("trot_run_steps_per_s_300", "steps/s", true, t.run_steps_per_second);
    sample("trot_physics_only_steps_per_s_300", "steps/s", true, t.replay_steps_per_second);
    sample("trot_control_overhead_pct", "%", false, 100.0 * t.overhead());
    sample("trot_run_steps_per_s_50", "steps/s", true,
           trot_run_vs_replay(model, s50, trot_seconds).run_steps_per_second);
    sample("trot_run_steps_per_s_300_merged_links", "steps/s", true,
           trot_run_vs_replay(model, s300, trot_seconds, true).run_steps_per_second);
    // Every self-collision pair tested, as PyBullet does: what sim/self_collision.hpp's pruning saves.
    const double all_pairs = trot_run_vs_replay(model, s300, trot_seconds, false, sim::Backend::bullet, false)
                                 .run_steps_per_second;
    sample("trot_run_steps_per_s_300_all_pairs", "steps/s", true, all_pairs);
    sample("self_collision_pruning_speedup", "x", true, t.run_steps_per_second / all_pairs);
    sample("controller_update_ns", "ns", false, controller_update_ns(quick ? 200000 : 1000000));
    const double one = runs_per_second(model, 1, 4, run_seconds);
    const double all = runs_per_second(model, threads, runs, run_seconds);
    sample("runs_per_s_1_thread", "runs/s", true, one);
    sample("runs_per_s_all_threads", "runs/s", true, all);
    sample("parallel_efficiency_pct", "%", true, 100.0 * all / (one * threads));
  }
  return figures;
}

nlohmann::json figures_json(const std::vector<BenchFigure>& figures) {
  nlohmann::json j = nlohmann::json::object();
  for (const BenchFigure& f : figures)
    j[f.name] = {{"median", f.median()},
                 {"min", f.min()},
                 {"max", f.max()},
                 {"unit", f.unit},
                 {"higher_is_better", f.higher_is_better},
                 {"samples", f.samples}};
  return j;
}

BenchBaseline read_bench_baseline(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw ConfigError(where + ": not a gaitsweep bench JSON file");
  BenchBaseline b;
  if (j.contains("figures")) {
    const nlohmann::json& figures = j.at("figures");
    if (!figures.is_object())
      throw ConfigError(where +
                        ": figures is missing or not an object; expected the file of "
                        "`gaitsweep bench --json FILE`");
    b.has_figures = true;
    for (const auto& [name, f] : figures.items()) {
      if (!f.is_object() || !f.contains("median") || !f.at("median").is_number())
        throw ConfigError(where + ": figures." + name + ".median is missing or not a number");
      b.figure_medians[name] = f.at("median").get<double>();
    }
  }
  if (j.contains("gait_checks")) {
    const nlohmann::json& checks = j.at("gait_checks");
    if (!checks.is_array()) throw ConfigError(where + ": gait_checks is not an array");
    b.has_gait_checks = true;
    for (const nlohmann::json& c : checks)
      if (c.is_object() && c.contains("name") && c.at("name").is_string() && c.contains("value") &&
          c.at("value").is_number())
        b.gait_values.emplace_back(c.at("name").get<std::string>(), c.at("value").get<double>());
  }
  return b;
}

std::vector<BenchCheck> compare_with_baseline(const std::vector<BenchFigure>& figures,
                                              const BenchBaseline& baseline, double tolerance) {
  std::vector<BenchCheck> checks;
  for (const BenchFigure& f : figures) {
    const auto it = baseline.figure_medians.find(f.name);
    if (it == baseline.figure_medians.end()) continue;
    const double base = it->second;
    BenchCheck c{"throughput", f.name, "", true};
    c.passed =
        f.higher_is_better ? f.median() >= base * (1 - tolerance) : f.median() <= base * (1 + tolerance);
    if (!c.passed) {
      char m[256];
      std::snprintf(m, sizeof m, "%s = %.1f %s against a baseline of %.1f (tolerance %.0f %%)",
                    f.name.c_str(), f.median(), f.unit.c_str(), base, 100 * tolerance);
      c.message = m;
    }
    checks.push_back(c);
  }
  return checks;
}

BackendComparison compare_backends(const sim::A1Model& model, sim::Backend peer, bool quick) {
  const int reps = quick ? 1 : 5;
  const int steps = quick ? 3000 : 10000;
  const double seconds = quick ? 3.0 : 10.0;
  const sim::SolverSettings solver;
  warm_up(model, solver, seconds);
  // The engines take turns, repetition after repetition, and each figure is the median of its repetitions:
  // a shared machine's slow spell then lands on both sides instead of on one figure.
  std::vector<double> standing, trot, ours_standing, ours_trot, ours_merged;
  BackendComparison c;
  c.peer = std::string(engine::name_of(peer));
  for (int r = 0; r < reps; ++r) {
    standing.push_back(standing_steps_per_second(model, solver, steps, false, peer));
    ours_standing.push_back(standing_steps_per_second(model, solver, steps));
    const TrotTiming theirs = trot_run_vs_replay(model, solver, seconds, false, peer);
    trot.push_back(theirs.run_steps_per_second);
    c.trot_v_base = theirs.result.v_base;
    c.trot_fell = theirs.result.fallen;
    const TrotTiming ours = trot_run_vs_replay(model, solver, seconds);
    ours_trot.push_back(ours.run_steps_per_second);
    c.ours_trot_v_base = ours.result.v_base;
    ours_merged.push_back(trot_run_vs_replay(model, solver, seconds, true).run_steps_per_second);
  }
  c.standing_steps_per_s = median(standing);
  c.trot_steps_per_s = median(trot);
  c.ours_standing_steps_per_s = median(ours_standing);
  c.ours_trot_steps_per_s = median(ours_trot);
  c.ours_merged_trot_steps_per_s = median(ours_merged);
  c.repetitions = reps;
  sim::WorldConfig wc;
  c.version = sim::make_world(peer, model, wc)->info().version;
  return c;
}

nlohmann::json to_json(const BackendComparison& c) {
  return {{"name", c.peer},
          {"version", c.version},
          {"standing_steps_per_s", c.standing_steps_per_s},
          {"trot_steps_per_s", c.trot_steps_per_s},
          {"trot_v_base", c.trot_v_base},
          {"trot_fell", c.trot_fell},
          {"ours_standing_steps_per_s", c.ours_standing_steps_per_s},
          {"ours_trot_steps_per_s", c.ours_trot_steps_per_s},
          {"ours_trot_v_base", c.ours_trot_v_base},
          {"ours_merged_trot_steps_per_s", c.ours_merged_trot_steps_per_s},
          {"merged_trot_ratio", c.ours_merged_trot_steps_per_s / c.trot_steps_per_s},
          {"standing_ratio", c.ours_standing_steps_per_s / c.standing_steps_per_s},
          {"trot_ratio", c.ours_trot_steps_per_s / c.trot_steps_per_s},
          {"repetitions", c.repetitions}};
}

}  // namespace gaitsweep::engine
