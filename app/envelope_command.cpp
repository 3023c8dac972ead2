// gaitsweep envelope: each gait's robustness envelope, the disturbance level at which half its runs fall.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>
#include <sstream>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/scenario_json.hpp"
#include "reports/envelope_report.hpp"
#include "search/envelope.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::cli {
namespace {

struct EnvelopeOptions {
  std::vector<std::string> gaits = {"trot", "walk", "bound", "pace", "pronk", "gallop"};
  std::vector<std::string> vary = {"payload", "friction"};
  std::vector<std::string> ranges;
  int replicates = 16;
  int grid = 5;
  int bisections = 4;
  double duration = 5.0;
  std::string base_file;
  std::string out = "envelope";
  int threads = 0;
};

// "payload=0:12" -> the range of payload.
void apply_range(search::EnvelopeSpec& spec, const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  if (eq == std::string::npos || colon == std::string::npos || colon < eq)
    throw engine::ConfigError("--range " + text + ": expected NAME=EASY:HARD, e.g. payload=0:6");
  const search::Disturbance d = engine::parse_enum<search::Disturbance>("--range", text.substr(0, eq));
  const auto it = std::find(spec.vary.begin(), spec.vary.end(), d);
  if (it == spec.vary.end())
    throw engine::ConfigError("--range " + text + ": " + text.substr(0, eq) + " is not among --vary");
  search::DisturbanceRange& r = spec.ranges[static_cast<std::size_t>(it - spec.vary.begin())];
  const std::string easy = text.substr(eq + 1, colon - eq - 1), hard = text.substr(colon + 1);
  // Decimal numbers as a user writes them (0.5, 12, 1e1): not hexadecimal, inf or nan, which strtod takes.
  static const std::regex decimal(R"(^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$)");
  const auto number = [&](const std::string& t) {
    const double v = std::regex_match(t, decimal) ? std::strtod(t.c_str(), nullptr) : std::nan("");
    if (!std::isfinite(v))
      throw engine::ConfigError(
          "--range " + text + ": " + (t.empty() ? std::string("an empty bound") : t) +
          " is not a decimal number; expected NAME=EASY:HARD with decimal numbers, e.g. "
          "payload=0:6");
    return v;
  };
  r.easy = number(easy);
  r.hard = number(hard);
}

std::string percent_text(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * p);
  return buf;
}

int execute(const EnvelopeOptions& o) {
  search::EnvelopeSpec spec;
  for (const std::string& g : o.gaits) {
    if (std::find(spec.gaits.begin(), spec.gaits.end(), g) != spec.gaits.end())
      throw engine::ConfigError("--gait " + g + " is given twice; each gait is one row of the envelope");
    spec.gaits.push_back(g);
  }
  for (const std::string& v : o.vary) {
    const search::Disturbance d = engine::parse_enum<search::Disturbance>("--vary", v);
    if (std::find(spec.vary.begin(), spec.vary.end(), d) != spec.vary.end())
      throw engine::ConfigError("--vary " + v + " is given twice");
    spec.vary.push_back(d);
    spec.ranges.push_back(search::default_range(d));
  }
  for (const std::string& r : o.ranges) apply_range(spec, r);
  spec.replicates = o.replicates;
  spec.grid = o.grid;
  spec.bisections = o.bisections;
  if (!o.base_file.empty()) {
    engine::require_input_file(o.base_file, "--base");
    engine::apply_scenario_json(
        spec.base, engine::parse_json_input(engine::read_file(o.base_file, "--base"), o.base_file),
        o.base_file);
  }
  spec.base.duration = o.duration;
  engine::Scheduler scheduler(o.threads);
  const sim::A1Model model = sim::default_a1_model();
  const auto t0 = std::chrono::steady_clock::now();
  const search::EnvelopeResult result = search::run_envelope(spec, model, scheduler, o.out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ostringstream settings;
  settings << spec.replicates << " replicates per level (each its own seed: CPG start, box field, payload "
           << "placement), " << spec.base.duration << " s runs on " << engine::name_of(spec.base.terrain)
           << " ground, a grid of " << spec.grid << " levels then " << spec.bisections
           << " bisections of the first 50 % crossing; a fall is the framework's rule or a failed run. With "
           << spec.replicates
           << " runs a level whose true fall rate is 25 % is judged on the wrong side of 50 % "
           << "with probability " << percent_text(engine::misjudged_probability(spec.replicates, 0.25))
           << ", one at 75 % with probability "
           << percent_text(engine::misjudged_probability(spec.replicates, 0.75))
           << ". Command: `gaitsweep envelope";
  for (const std::string& g : spec.gaits) settings << " --gait " << g;
  for (const std::string& v : o.vary) settings << " --vary " << v;
  for (const std::string& r : o.ranges) settings << " --range " << r;
  settings << " --replicates " << spec.replicates << " --grid " << spec.grid << " --bisections "
           << spec.bisections << " --duration " << spec.base.duration;
  if (!o.base_file.empty()) settings << " --base " << o.base_file;
  settings << "`.";
  for (const std::string& why : result.rejected)
    std::fprintf(stderr, "gaitsweep: %s: not counted; its level ran again\n", why.c_str());
  reports::write_envelope_outputs(o.out, result.cells, settings.str());
  std::printf("%s", reports::envelope_table(result.cells).c_str());
  std::printf(
      "%ld runs simulated in %.0f s on %d threads, %ld levels resumed; wrote %s/envelope.md, "
      "envelope.csv, envelope.png, envelope.svg\n",
      result.runs_simulated, seconds, scheduler.threads(), result.levels_resumed, o.out.c_str());
  return kExitOk;
}

}  // namespace

void add_envelope_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<EnvelopeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "envelope", "Each gait's robustness envelope: the disturbance level at which half its runs fall");
  cmd->add_option("--gait", o->gaits, "presets (repeatable; default the six hand-tuned gaits)");
  cmd->add_option("--vary", o->vary,
                  "disturbances (repeatable): " + engine::accepted_names<search::Disturbance>(", ") +
                      " (default payload, friction)");
  cmd->add_option(
      "--range", o->ranges,
      "NAME=EASY:HARD overrides a disturbance's range (defaults: payload=0:16 kg, friction=1:0.05, "
      "box-height=0.005:0.15 m, push=0:40 N s along y at t = 2 s over 0.1 s)");
  cmd->add_option("--replicates", o->replicates, "runs per level")
      ->check(count_range(100000))
      ->capture_default_str();
  cmd->add_option("--grid", o->grid, "coarse levels from easy to hard, ends included")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  cmd->add_option("--bisections", o->bisections, "halvings of the 50 % bracket after the grid")
      ->check(CLI::Range(0, 30))
      ->capture_default_str();
  cmd->add_option("--duration", o->duration, "simulated seconds per run")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  cmd->add_option("--base", o->base_file,
                  "scenario JSON the runs start from (terrain, push time, ...); its gait is replaced");
  cmd->add_option("--out", o->out, "folder (resumable: a killed envelope goes on where it stopped)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "0: every core")->check(threads_range())->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = execute(*o); });
}

}  // namespace gaitsweep::cli
