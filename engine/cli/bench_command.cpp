// gaitsweep bench: throughput and gait-quality benchmarks for users' CI, with baseline comparison and JUnit
// output.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <tbb/info.h>
#include <nlohmann/json.hpp>

#include "engine/cli/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/gait_checks.hpp"
#include "engine/throughput.hpp"
#ifdef GAITSWEEP_HAVE_MUJOCO
#include "engine/mujoco_peer.hpp"
#endif

namespace gaitsweep::cli {
namespace {

struct BenchOptions {
  bool quick = false;
  std::string suite = "all";
  std::string json_file;
  std::string compare_file;
  double tolerance = 10.0;  // [%]
  std::string junit_file;
  std::string expectations_file;
  int threads = 0;
  std::string peer;
};

struct Figure {
  std::string name, unit;
  bool higher_is_better = true;
  std::vector<double> samples;
  [[nodiscard]] double median() const {
    std::vector<double> s = samples;
    std::sort(s.begin(), s.end());
    return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
  }
  [[nodiscard]] double min() const { return *std::min_element(samples.begin(), samples.end()); }
  [[nodiscard]] double max() const { return *std::max_element(samples.begin(), samples.end()); }
};

struct Check {
  std::string suite, name, message;
  bool passed = true;
};

std::vector<Figure> throughput(const sim::A1Model& model, const BenchOptions& o, int threads) {
  const int reps = o.quick ? 3 : 5;
  const int steps = o.quick ? 3000 : 10000;
  const double trot_seconds = o.quick ? 3.0 : 10.0;
  const int runs = 4 * threads;  // a whole number of runs per thread: no tail in the all-threads figure
  const double run_seconds = o.quick ? 2.0 : 3.0;
  sim::SolverSettings s300, s50, s300x, s50x;
  s50.iterations = 50;
  s300x.residual_threshold = 0;
  s50x.iterations = 50;
  s50x.residual_threshold = 0;
  std::vector<Figure> figures;
  auto sample = [&](const std::string& name, const std::string& unit, bool higher_is_better, double value) {
    auto it = std::find_if(figures.begin(), figures.end(), [&](const Figure& f) { return f.name == name; });
    if (it == figures.end()) it = figures.insert(figures.end(), Figure{name, unit, higher_is_better, {}});
    it->samples.push_back(value);
  };
  for (int r = 0; r < reps; ++r) {
    sample("standing_steps_per_s_300", "steps/s", true,
           engine::standing_steps_per_second(model, s300, steps));
    sample("standing_steps_per_s_50", "steps/s", true, engine::standing_steps_per_second(model, s50, steps));
    sample("standing_steps_per_s_300_no_early_exit", "steps/s", true,
           engine::standing_steps_per_second(model, s300x, steps / 5));
    sample("standing_steps_per_s_50_no_early_exit", "steps/s", true,
           engine::standing_steps_per_second(model, s50x, steps / 5));
    sample("standing_steps_per_s_300_merged_links", "steps/s", true,
           engine::standing_steps_per_second(model, s300, steps, true));
    const engine::TrotTiming t = engine::trot_run_vs_replay(model, s300, trot_seconds);
    sample("trot_run_steps_per_s_300", "steps/s", true, t.run_steps_per_second);
    sample("trot_physics_only_steps_per_s_300", "steps/s", true, t.replay_steps_per_second);
    sample("trot_control_overhead_pct", "%", false, 100.0 * t.overhead());
    sample("trot_run_steps_per_s_50", "steps/s", true,
           engine::trot_run_vs_replay(model, s50, trot_seconds).run_steps_per_second);
    sample("trot_run_steps_per_s_300_merged_links", "steps/s", true,
           engine::trot_run_vs_replay(model, s300, trot_seconds, true).run_steps_per_second);
    sample("controller_update_ns", "ns", false, engine::controller_update_ns(o.quick ? 200000 : 1000000));
    const double one = engine::runs_per_second(model, 1, 4, run_seconds);
    const double all = engine::runs_per_second(model, threads, runs, run_seconds);
    sample("runs_per_s_1_thread", "runs/s", true, one);
    sample("runs_per_s_all_threads", "runs/s", true, all);
    sample("parallel_efficiency_pct", "%", true, 100.0 * all / (one * threads));
  }
  return figures;
}

void write_junit(const std::string& path, const std::vector<Check>& checks) {
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '&')
        o += "&amp;";
      else if (c == '<')
        o += "&lt;";
      else if (c == '>')
        o += "&gt;";
      else if (c == '"')
        o += "&quot;";
      else
        o += c;
    }
    return o;
  };
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  const auto failures = std::count_if(checks.begin(), checks.end(), [](const Check& c) { return !c.passed; });
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"gaitsweep bench\" tests=\""
      << checks.size() << "\" failures=\"" << failures << "\">\n";
  for (const std::string suite : {"throughput", "gaits"}) {
    std::vector<const Check*> in;
    for (const Check& c : checks)
      if (c.suite == suite) in.push_back(&c);
    if (in.empty()) continue;
    const auto f = std::count_if(in.begin(), in.end(), [](const Check* c) { return !c->passed; });
    out << "  <testsuite name=\"" << suite << "\" tests=\"" << in.size() << "\" failures=\"" << f << "\">\n";
    for (const Check* c : in) {
      out << "    <testcase classname=\"gaitsweep.bench." << suite << "\" name=\"" << esc(c->name) << "\"";
      if (c->passed)
        out << "/>\n";
      else
        out << ">\n      <failure message=\"" << esc(c->message) << "\"/>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

int execute(const BenchOptions& o) {
  if (o.suite != "all" && o.suite != "throughput" && o.suite != "gaits")
    throw engine::ConfigError("--suite " + o.suite + " is unknown; accepted: all, throughput, gaits");
  if (!(o.tolerance >= 0 && o.tolerance < 100))
    throw engine::ConfigError("--tolerance " + std::to_string(o.tolerance) +
                              " is out of range; expected 0 <= PCT < 100");
  nlohmann::json baseline;
  if (!o.compare_file.empty()) {
    std::ifstream in(o.compare_file);
    if (!in) throw engine::ConfigError("--compare: cannot open '" + o.compare_file + "'");
    baseline = nlohmann::json::parse(in, nullptr, false);
    if (baseline.is_discarded() || !baseline.is_object())
      throw engine::ConfigError(o.compare_file + ": not a gaitsweep bench JSON file");
  }
  nlohmann::json expectations = engine::default_gait_expectations();
  if (!o.expectations_file.empty()) {
    std::ifstream in(o.expectations_file);
    if (!in) throw engine::ConfigError("--expectations: cannot open '" + o.expectations_file + "'");
    expectations = nlohmann::json::parse(in, nullptr, false);
    if (expectations.is_discarded()) throw engine::ConfigError(o.expectations_file + ": not valid JSON");
  }
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  const sim::A1Model model = sim::default_a1_model();
  const double tol = o.tolerance / 100.0;
  const bool to_stdout = o.json_file == "-";
  FILE* text = to_stdout ? stderr : stdout;

  nlohmann::json report = {{"threads", threads}, {"quick", o.quick}, {"figures", nlohmann::json::object()}};
  std::vector<Check> checks;
  if (o.suite != "gaits") {
    std::fprintf(text, "%-40s %12s %12s %12s  %s\n", "throughput (one process, compare as ratios)", "median",
                 "min", "max", "unit");
    for (const Figure& f : throughput(model, o, threads)) {
      std::fprintf(text, "%-40s %12.1f %12.1f %12.1f  %s\n", f.name.c_str(), f.median(), f.min(), f.max(),
                   f.unit.c_str());
      report["figures"][f.name] = {{"median", f.median()},
                                   {"min", f.min()},
                                   {"max", f.max()},
                                   {"unit", f.unit},
                                   {"higher_is_better", f.higher_is_better},
                                   {"samples", f.samples}};
      if (baseline.contains("figures") && baseline["figures"].contains(f.name)) {
        const double base = baseline["figures"][f.name]["median"].get<double>();
        Check c{"throughput", f.name, "", true};
        c.passed = f.higher_is_better ? f.median() >= base * (1 - tol) : f.median() <= base * (1 + tol);
        if (!c.passed) {
          char m[256];
          std::snprintf(m, sizeof m, "%s = %.1f %s against a baseline of %.1f (tolerance %.0f %%)",
                        f.name.c_str(), f.median(), f.unit.c_str(), base, o.tolerance);
          c.message = m;
        }
        checks.push_back(c);
      }
    }
  }
  if (o.suite != "throughput") {
    std::fprintf(text, "\n%-28s %10s %20s  %s\n", "gait check", "value", "band", "result");
    nlohmann::json gait_json = nlohmann::json::array();
    for (const engine::GaitCheck& g :
         engine::run_gait_checks(model, expectations, threads, o.compare_file.empty() ? 0.0 : tol)) {
      char band[64];
      std::snprintf(band, sizeof band, "[%.3g, %.3g]", g.lo, g.hi);
      std::fprintf(text, "%-28s %10.3f %20s  %s\n", g.name.c_str(), g.value, band,
                   g.passed ? "ok" : g.message.c_str());
      gait_json.push_back(
          {{"name", g.name}, {"value", g.value}, {"lo", g.lo}, {"hi", g.hi}, {"passed", g.passed}});
      checks.push_back({"gaits", g.name, g.message, g.passed});
    }
    report["gait_checks"] = gait_json;
  }
  if (!o.peer.empty()) {
    if (o.peer != "mujoco") throw engine::ConfigError("--peer " + o.peer + " is unknown; accepted: mujoco");
#ifdef GAITSWEEP_HAVE_MUJOCO
    const int steps = o.quick ? 3000 : 10000;
    const double seconds = o.quick ? 3.0 : 10.0;
    const engine::PeerFigures peer = engine::mujoco_peer(steps, seconds);
    const double ours_standing = engine::standing_steps_per_second(model, sim::SolverSettings{}, steps);
    const double ours_trot =
        engine::trot_run_vs_replay(model, sim::SolverSettings{}, seconds).run_steps_per_second;
    std::fprintf(text, "\npeer: MuJoCo %s (same URDF, free base, torque motors, default Newton solver)\n",
                 peer.version.c_str());
    std::fprintf(text, "%-28s %14s %14s %10s\n", "", "gaitsweep", "MuJoCo", "ratio");
    std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "standing steps/s", ours_standing,
                 peer.standing_steps_per_s, ours_standing / peer.standing_steps_per_s);
    std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "trot run steps/s", ours_trot, peer.trot_steps_per_s,
                 ours_trot / peer.trot_steps_per_s);
    std::fprintf(text, "MuJoCo trot: v_base %.3f m/s, %s\n", peer.trot_v_base,
                 peer.trot_fell ? "fell" : "did not fall");
    report["peer"] = {{"name", "mujoco"},
                      {"version", peer.version},
                      {"standing_steps_per_s", peer.standing_steps_per_s},
                      {"trot_steps_per_s", peer.trot_steps_per_s},
                      {"trot_v_base", peer.trot_v_base},
                      {"trot_fell", peer.trot_fell},
                      {"ours_standing_steps_per_s", ours_standing},
                      {"ours_trot_steps_per_s", ours_trot},
                      {"standing_ratio", ours_standing / peer.standing_steps_per_s},
                      {"trot_ratio", ours_trot / peer.trot_steps_per_s}};
#else
    throw std::runtime_error(
        "--peer mujoco: this gaitsweep was built without MuJoCo (install libmujoco-dev, rebuild)");
#endif
  }
  if (!o.json_file.empty()) {
    if (to_stdout) {
      std::cout << report.dump() << '\n';
    } else {
      std::ofstream out(o.json_file);
      if (!out) throw std::runtime_error("cannot write '" + o.json_file + "'");
      out << report.dump(2) << '\n';
    }
  }
  if (!o.junit_file.empty()) write_junit(o.junit_file, checks);
  const auto failed = std::count_if(checks.begin(), checks.end(), [](const Check& c) { return !c.passed; });
  if (failed > 0) {
    std::fprintf(text, "\n%ld check(s) failed:\n", static_cast<long>(failed));
    for (const Check& c : checks)
      if (!c.passed) std::fprintf(text, "  %s: %s\n", c.name.c_str(), c.message.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Throughput and gait-quality benchmarks, with baseline comparison");
  cmd->add_flag("--quick", o->quick, "fewer and shorter repetitions (under a minute)");
  cmd->add_option("--suite", o->suite, "all | throughput | gaits")->capture_default_str();
  cmd->add_option("--json", o->json_file, "write the figures and checks as JSON (- for one line on stdout)");
  cmd->add_option("--compare", o->compare_file,
                  "a previous --json file: fail when a figure drops beyond --tolerance");
  cmd->add_option("--tolerance", o->tolerance,
                  "allowed drop of a throughput figure, and widening of gait bands [%]")
      ->capture_default_str();
  cmd->add_option("--junit", o->junit_file, "write a JUnit XML file with one test case per check");
  cmd->add_option("--expectations", o->expectations_file,
                  "gait expectations JSON (default: the shipped one)");
  cmd->add_option("--threads", o->threads, "threads for the all-threads figures (default: all cores)");
  cmd->add_option("--peer", o->peer, "also time the same model and scenarios in another engine: mujoco");
  cmd->callback([o, &exit_code] { exit_code = execute(*o); });
}

}  // namespace gaitsweep::cli
