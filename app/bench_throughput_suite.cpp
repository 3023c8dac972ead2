// The throughput figures of `gaitsweep bench` (and their comparison with a baseline), the self-collision
// analysis, and --peer: the same model and trot scenario on another physics backend.

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/bench_suites.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "sim/self_collision.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::cli {

// The throughput figures (and their comparison with the baseline's), and the self-collision analysis.
void throughput_suite(BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const engine::BenchBaseline& baseline = run.baseline;
  const double tol = run.tol;
  std::vector<engine::BenchCheck>& checks = run.checks;
  std::fprintf(text, "%-40s %12s %12s %12s  %s\n", "throughput (one process, compare as ratios)", "median",
               "min", "max", "unit");
  const std::vector<engine::BenchFigure> figures = engine::throughput_figures(model, o.quick, threads);
  for (const engine::BenchFigure& f : figures) {
    const char* row = f.unit == "x" ? "%-40s %12.3f %12.3f %12.3f  %s\n" : "%-40s %12.1f %12.1f %12.1f  %s\n";
    std::fprintf(text, row, f.name.c_str(), f.median(), f.min(), f.max(), f.unit.c_str());
  }
  report["figures"] = engine::figures_json(figures);
  // The analysis the worlds skipped pairs by, attached when the model was loaded.
  const sim::SelfCollisionPairs* attached =
      model.self_collision ? model.self_collision->find(model) : nullptr;
  const sim::SelfCollisionPairs pairs = attached ? *attached : sim::analyse_self_collision(model);
  const int parent_child = pairs.count(sim::PairVerdict::parent_child);
  const int can_touch = pairs.count(sim::PairVerdict::can_touch);
  const int apart = pairs.count(sim::PairVerdict::cannot_touch);
  const int undecided = pairs.count(sim::PairVerdict::undecided);
  std::fprintf(text,
               "self-collision: %zu link pairs; %d parent-child (never tested), %d can touch, %d proven "
               "apart (skipped), %d undecided (tested)\n",
               pairs.pairs.size(), parent_child, can_touch, apart, undecided);
  report["self_collision"] = {{"pairs", pairs.pairs.size()}, {"parent_child", parent_child},
                              {"can_touch", can_touch},      {"cannot_touch", apart},
                              {"undecided", undecided},      {"contact_distance", pairs.contact_distance}};
  const std::vector<engine::BenchCheck> compared = engine::compare_with_baseline(figures, baseline, tol);
  if (!o.compare_file.empty() && compared.empty())
    throw engine::ConfigError("--compare " + o.compare_file +
                              ": the baseline has none of this bench's figures, so nothing can be compared");
  checks.insert(checks.end(), compared.begin(), compared.end());
}

// --peer: the same model and trot scenario on another physics backend.
void peer_comparison(BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const sim::Backend peer = engine::parse_enum<sim::Backend>("backend", o.peer);
  if (peer == sim::Backend::bullet)
    throw engine::ConfigError("--peer bullet compares Bullet with itself; accepted: mujoco");
  const engine::BackendComparison c = engine::compare_backends(model, peer, o.quick);
  std::fprintf(text,
               "\npeer: %s %s (the same model and trot scenario through the same rollout; medians of %d "
               "repetitions in turns)\n",
               c.peer.c_str(), c.version.c_str(), c.repetitions);
  std::fprintf(text, "%-28s %14s %14s %10s\n", "", "gaitsweep", c.peer.c_str(), "ratio");
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "standing steps/s", c.ours_standing_steps_per_s,
               c.standing_steps_per_s, c.ours_standing_steps_per_s / c.standing_steps_per_s);
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "trot run steps/s", c.ours_trot_steps_per_s,
               c.trot_steps_per_s, c.ours_trot_steps_per_s / c.trot_steps_per_s);
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "trot run, merged links", c.ours_merged_trot_steps_per_s,
               c.trot_steps_per_s, c.ours_merged_trot_steps_per_s / c.trot_steps_per_s);
  std::fprintf(text, "%s trot: v_base %.3f m/s (bullet %.3f), %s\n", c.peer.c_str(), c.trot_v_base,
               c.ours_trot_v_base, c.trot_fell ? "fell" : "did not fall");
  report["peer"] = engine::to_json(c);
}

}  // namespace gaitsweep::cli
