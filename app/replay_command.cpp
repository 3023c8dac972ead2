// gaitsweep replay: a run trace as a self-contained 3D page (play, pause, scrub, speed; CPG and attitude
// curves under the view).

#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario.hpp"
#include "engine/scenario_json.hpp"
#include "reports/replay_page.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::cli {

void add_replay_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string trace;
    std::string out = "replay.html";
    std::string run_json;
    double fps = 50;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("replay", "A run trace as a 3D page: the A1, the ground, the boxes, contacts");
  cmd->add_option("trace", o->trace, "a CSV written by gaitsweep run --trace")->required();
  cmd->add_option("--out", o->out, "the page to write")->capture_default_str();
  cmd->add_option("--json", o->run_json,
                  "the run's JSON (gaitsweep run --json): its scenario gives the terrain and the title");
  cmd->add_option("--fps", o->fps, "frames kept per simulated second")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd->callback([o, &exit_code] {
    engine::require_output_file(o->out, "--out");  // the inputs are checked as they are read
    engine::Scenario s;
    reports::ReplayOptions options;
    options.fps = o->fps;
    if (!o->run_json.empty()) {
      const nlohmann::json j =
          engine::parse_json_input(engine::read_file(o->run_json, "--json"), o->run_json);
      if (!j.is_object() || !j.contains("scenario"))
        throw engine::ConfigError(o->run_json +
                                  ": no \"scenario\"; expected the file of gaitsweep run --json");
      engine::apply_scenario_json(s, j.at("scenario"), o->run_json);
      options.meta = replay_meta(s, j.contains("result") ? std::optional(engine::run_result_from_json(
                                                               j.at("result"), o->run_json + ": result"))
                                                         : std::nullopt);
      options.title = "gaitsweep replay: " + s.preset;
    }
    const reports::Trace t = reports::read_trace(o->trace);
    reports::write_replay_page(o->out, t, sim::default_a1_model(), engine::world_config(s).terrain, options);
    std::printf("wrote %s (%zu trace rows)\n", o->out.c_str(), t.rows());
    exit_code = kExitOk;
  });
}

nlohmann::json replay_meta(const engine::Scenario& s, const std::optional<engine::RunResult>& result) {
  nlohmann::json m = {{"gait", s.preset},
                      {"controller", std::string(engine::name_of(s.params.controller))},
                      {"terrain", std::string(engine::name_of(s.terrain))},
                      {"duration", s.duration}};
  if (result) {
    m["outcome"] = std::string(engine::name_of(result->status));
    m["v_base [m/s]"] = result->v_base;
  }
  return m;
}

}  // namespace gaitsweep::cli
