// The gait-quality checks of `gaitsweep bench` against their expectations (and a baseline's values).

#include <cmath>

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/bench_suites.hpp"
#include "engine/bench/gait_checks.hpp"
#include "engine/config_error.hpp"

namespace gaitsweep::cli {

// The gait-quality checks against their expectations (and against the baseline's values).
void gait_suite(BenchRun& run) {
  const nlohmann::json& expectations = run.expectations;
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const double tol = run.tol;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const engine::BenchBaseline& baseline = run.baseline;
  std::vector<engine::BenchCheck>& checks = run.checks;
  std::fprintf(text, "\n%-28s %10s %20s  %s\n", "gait check", "value", "band", "result");
  nlohmann::json gait_json = nlohmann::json::array();
  int compared = 0;
  for (const engine::GaitCheck& g :
       engine::run_gait_checks(model, expectations, threads, o.compare_file.empty() ? 0.0 : tol)) {
    // Against the baseline's value of the same check, when it has one (the runs are deterministic).
    for (const auto& [name, base] : baseline.gait_values) {
      if (name != g.name) continue;
      const bool same = std::abs(g.value - base) <= tol * std::abs(base) + 1e-12;
      char m[256];
      std::snprintf(m, sizeof m, "%s = %.4g against a baseline of %.4g (tolerance %.0f %%)", g.name.c_str(),
                    g.value, base, 100 * tol);
      checks.push_back({"gaits-baseline", g.name, same ? "" : m, same});
      ++compared;
    }
    char band[64];
    std::snprintf(band, sizeof band, "[%.3g, %.3g]", g.lo, g.hi);
    std::fprintf(text, "%-28s %10.3f %20s  %s\n", g.name.c_str(), g.value, band,
                 g.passed ? "ok" : g.message.c_str());
    gait_json.push_back(
        {{"name", g.name}, {"value", g.value}, {"lo", g.lo}, {"hi", g.hi}, {"passed", g.passed}});
    checks.push_back({"gaits", g.name, g.message, g.passed});
  }
  report["gait_checks"] = gait_json;
  if (o.suite == "gaits" && !o.compare_file.empty() && compared == 0)
    throw engine::ConfigError(
        "--compare " + o.compare_file +
        ": the baseline has none of this bench's gait checks, so nothing can be compared");
}

}  // namespace gaitsweep::cli
