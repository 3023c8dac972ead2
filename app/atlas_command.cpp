// gaitsweep atlas: which gait is cheapest at each speed, validated on fresh replicates.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "reports/atlas_report.hpp"
#include "search/atlas.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::cli {
namespace {

struct AtlasOptions {
  std::string preset = "atlas-flat";
  std::string spec_file;
  std::vector<std::string> gaits;
  int points = 0;      ///< 0: the spec's trials
  int replicates = 0;  ///< 0: the spec's
  engine::AtlasSettings settings;
  std::string out = "atlas";
  int threads = 0;
};

// The screen's specification: the file or preset, with the command line's gaits, points and replicates.
search::SearchSpec screen_spec(const AtlasOptions& o) {
  nlohmann::json j;
  std::string where;
  if (!o.spec_file.empty()) {
    engine::require_input_file(o.spec_file, "--spec");
    j = engine::parse_json_input(engine::read_file(o.spec_file, "--spec"), o.spec_file);
    where = o.spec_file;
  } else {
    j = search::search_preset(o.preset);
    where = "preset " + o.preset;
  }
  if (!j.is_object()) throw engine::ConfigError(where + ": expected a JSON object (a search specification)");
  if (!o.gaits.empty()) j["gaits"] = o.gaits;
  if (o.points > 0) j["trials"] = o.points;
  if (o.replicates > 0) j["replicates"] = o.replicates;
  return search::parse_search_spec(j, where);
}

std::string command_line(const AtlasOptions& o) {
  std::ostringstream c;
  c << "gaitsweep atlas";
  if (!o.spec_file.empty())
    c << " --spec " << o.spec_file;
  else
    c << " --preset " << o.preset;
  for (const std::string& g : o.gaits) c << " --gait " << g;
  if (o.points > 0) c << " --points " << o.points;
  if (o.replicates > 0) c << " --replicates " << o.replicates;
  const engine::AtlasSettings& s = o.settings;
  c << " --band " << s.band_width << " --contenders " << s.contenders << " --fresh " << s.fresh
    << " --holdout " << s.holdout << " --transfer " << s.transfer << " --ramp-replicates "
    << s.ramp_replicates << " --ramp-seconds " << s.ramp_seconds_per_band << " --max-fall-rate "
    << s.max_fall_rate << " --confidence " << s.confidence << " --front-popsize " << s.front_popsize
    << " --front-generations " << s.front_generations << " --front-replicates " << s.front_replicates;
  if (!s.check_backend.empty()) c << " --check-backend " << s.check_backend;
  return c.str();
}

int execute(const AtlasOptions& o) {
  search::AtlasSpec spec{screen_spec(o), o.settings};
  search::validate(spec);
  install_interrupt_handlers("stopping once the runs in flight are saved");
  const sim::A1Model model = sim::default_a1_model();
  const auto t0 = std::chrono::steady_clock::now();
  const search::AtlasOutcome outcome = search::run_atlas(spec, model, o.threads, o.out, &stop_requested());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& why : outcome.rejected)
    std::fprintf(stderr, "gaitsweep: %s: not counted; its runs ran again\n", why.c_str());
  for (const std::string& why : outcome.skipped_ramps)
    std::fprintf(stderr, "gaitsweep: the speed ramp of %s cannot run: %s\n",
                 why.substr(0, why.find(':')).c_str(), why.substr(why.find(':') + 2).c_str());
  if (outcome.interrupted) {
    std::fprintf(stderr,
                 "gaitsweep: interrupted after %ld runs; every finished run is saved in %s. Resume with the "
                 "same command.\n",
                 outcome.runs_simulated, o.out.c_str());
    return kExitInterrupted;
  }
  const search::SearchSpec& s = spec.screen;
  const engine::AtlasSettings& a = spec.settings;
  std::ostringstream settings;
  settings << "Per gait, " << *s.points_per_gait() << " points of the screen (" << s.dimensions.size()
           << " dimensions";
  for (const search::Dimension& d : s.dimensions)
    settings << (&d == &s.dimensions.front() ? ": " : ", ") << d.name;
  settings << ") on " << s.replicates << " replicates each"
           << (a.front_popsize > 0
                   ? ", and the front stage's " +
                         std::to_string(a.front_popsize * (a.front_generations + 1)) +
                         " (NSGA-II on speed against cost, " + std::to_string(a.front_popsize) +
                         " a generation) on " + std::to_string(a.front_replicates)
                   : std::string())
           << "; speed bands of " << a.band_width << " m/s; "
           << (a.transfer > 0 ? "each band's cheapest point also moved to the bands up to " +
                                    std::to_string(a.transfer) +
                                    " away by scaling both frequencies to their speed (the speed transfer); "
                              : std::string())
           << "per band the " << a.contenders << " cheapest points that kept the fall rate at most "
           << a.max_fall_rate << " re-run on " << a.fresh
           << " fresh paired replicates, the cheapest that still kept it and the band measured on "
           << a.holdout << " hold-out replicates the choice never saw (the claim); intervals at "
           << 100 * a.confidence << " %"
           << (a.check_backend.empty() ? std::string()
                                       : "; every cell that holds re-scored in " + a.check_backend +
                                             " on the same hold-out replicates")
           << ". Command: `" << command_line(o) << "`.";
  reports::write_atlas_outputs(o.out, outcome.atlas, settings.str());
  std::printf("%s\n%s", reports::atlas_bands_table(outcome.atlas).c_str(),
              reports::atlas_switches_text(outcome.atlas).c_str());
  if (!outcome.atlas.ramps.empty())
    std::printf("\nthe speed ramp, the atlas's schedule beside each gait's own:\n%s",
                reports::atlas_ramp_table(outcome.atlas).c_str());
  std::printf(
      "%ld runs simulated in %.0f s; %llu runs of the screen and the front stage taken from their logs "
      "(resumed, "
      "or a point asked again) and %ld cell lines resumed; wrote %s/atlas.md, "
      "report.html, atlas.csv, atlas.json, atlas.png, atlas.svg\n",
      outcome.runs_simulated, seconds, static_cast<unsigned long long>(outcome.screen_resumed),
      outcome.lines_resumed, o.out.c_str());
  return kExitOk;
}

}  // namespace

void add_atlas_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<AtlasOptions>();
  CLI::App* cmd = app.add_subcommand(
      "atlas",
      "Which gait is cheapest at each speed: the least cost of transport per gait and speed band, "
      "validated on fresh replicates");
  auto* spec =
      cmd->add_option("--spec", o->spec_file,
                      "the screen: a search specification (JSON) of a fixed design without validation");
  auto* preset =
      cmd->add_option(
             "--preset", o->preset,
             "a shipped screen: atlas-flat (flat ground) or atlas-boxes (the box field, a 3 kg payload)")
          ->capture_default_str();
  spec->excludes(preset);
  cmd->add_option("--gait", o->gaits, "presets (repeatable; default the screen's)");
  cmd->add_option("--points", o->points, "points per gait of the screen (default the screen's trials)")
      ->check(count_range(1000000));
  cmd->add_option("--replicates", o->replicates, "runs per screened point (default the screen's)")
      ->check(count_range(100000));
  cmd->add_option("--band", o->settings.band_width, "width of a speed band [m/s]")->capture_default_str();
  cmd->add_option("--contenders", o->settings.contenders, "per band, the screen's cheapest points re-run")
      ->capture_default_str();
  cmd->add_option("--fresh", o->settings.fresh, "fresh replicates per contender")->capture_default_str();
  cmd->add_option("--holdout", o->settings.holdout, "replicates of the chosen point's claim")
      ->capture_default_str();
  cmd->add_option("--max-fall-rate", o->settings.max_fall_rate, "the fall-rate constraint of every stage")
      ->capture_default_str();
  cmd->add_option("--confidence", o->settings.confidence, "of the intervals and of \"separated\"")
      ->capture_default_str();
  cmd->add_option("--transfer", o->settings.transfer,
                  "each band's cheapest point also tried in the bands this near, its frequencies scaled to "
                  "their speed (0: off)")
      ->capture_default_str();
  cmd->add_option("--ramp-replicates", o->settings.ramp_replicates,
                  "replicates of the speed ramp: the atlas's schedule beside each gait's own (0: none)")
      ->capture_default_str();
  cmd->add_option("--ramp-seconds", o->settings.ramp_seconds_per_band,
                  "how long the ramp commands each band [s]")
      ->capture_default_str();
  cmd->add_option("--front-popsize", o->settings.front_popsize,
                  "the front stage: NSGA-II points a generation per gait, on speed against cost (0: none)")
      ->capture_default_str();
  cmd->add_option("--front-generations", o->settings.front_generations,
                  "the front stage's generations after the first")
      ->capture_default_str();
  cmd->add_option("--front-replicates", o->settings.front_replicates, "runs per point of the front stage")
      ->capture_default_str();
  cmd->add_option("--check-backend", o->settings.check_backend,
                  "re-score every cell that holds in another physics engine (mujoco) on the hold-out's "
                  "replicates; a gait is called cheapest where both engines agree");
  cmd->add_option("--out", o->out, "folder (resumable: a killed atlas goes on where it stopped)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "0: every core")->check(threads_range())->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = execute(*o); });
}

}  // namespace gaitsweep::cli
