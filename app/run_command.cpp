// gaitsweep run: one complete run, printed as a short summary and optionally written as JSON and a CSV trace.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"
#include "engine/records/replicate_stats.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/scenario_json.hpp"
#include "engine/schedule_json.hpp"
#include "engine/scheduler.hpp"
#include "reports/html_page.hpp"
#include "reports/replay_page.hpp"
#include "search/atlas.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::cli {
namespace {

struct RunOptions {
  std::string gait = "trot";
  std::string controller;
  std::optional<double> vmc_attitude;
  std::optional<double> vmc_damping;
  std::optional<double> heading;
  std::string direction;
  std::optional<double> alpha, beta;
  std::vector<std::string> sets;
  std::string params_file;
  std::string schedule;
  int replicates = 1;
  int threads = 0;
  std::string trace_file;
  int trace_every = 1;
  std::string json_file;
  std::string replay_file;
  std::string model_file;
  std::string inertia = "pybullet";
  // One flag per scenario field the table marks for the command line (engine/scenario_fields.cpp).
  struct FieldFlag {
    const engine::ScenarioField* field;
    CLI::Option* option = nullptr;
    std::string text;
    bool on = false;
  };
  std::vector<FieldFlag> fields;
};

std::string flag_name(std::string_view field) {
  std::string s = "--" + std::string(field);
  for (char& c : s)
    if (c == '_' || c == '.') c = '-';  // push.impulse -> --push-impulse
  return s;
}

// The gait parameters the command line sets (--controller, --direction and its angles, the VMC and heading
// flags, --set), on top of `p`: the run's parameters, and each segment's of a schedule.
void apply_command_line_params(gaits::GaitParams& p, const RunOptions& o) {
  if (!o.controller.empty())
    p.controller = engine::parse_enum<gaits::ControllerKind>("controller", o.controller);
  if (!o.direction.empty()) p.foot.direction = engine::parse_enum<gaits::Direction>("direction", o.direction);
  if (o.alpha || o.beta) {
    if (p.foot.direction != gaits::Direction::diagonal && !o.direction.empty() && o.direction != "diagonal")
      throw engine::ConfigError(
          "--dir-alpha/--dir-beta apply to --direction diagonal only; got --direction " + o.direction);
    p.foot.direction = gaits::Direction::diagonal;
    if (o.alpha) gaits::set_param(p, "dir_alpha", *o.alpha);
    if (o.beta) gaits::set_param(p, "dir_beta", *o.beta);
  }
  if (o.vmc_attitude) gaits::set_param(p, "k_att", *o.vmc_attitude);
  if (o.vmc_damping) gaits::set_param(p, "d_att", *o.vmc_damping);
  if (o.heading) {
    p.heading_control = true;
    gaits::set_param(p, "psi_target", *o.heading);
  }
  for (const std::string& kv : o.sets) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) throw engine::ConfigError("--set " + kv + ": expected name=value");
    const std::string name = kv.substr(0, eq);
    if (const std::optional<std::string> tiny = engine::underflowing_number(kv.substr(eq + 1)))
      throw engine::ConfigError(engine::underflow_message("--set " + kv, *tiny));
    const nlohmann::json value =
        engine::try_parse_json(kv.substr(eq + 1)).value_or(kv.substr(eq + 1));  // "16pi" and friends
    try {
      engine::apply_params_json(p, nlohmann::json{{name, value}}, "--set");
    } catch (const std::invalid_argument& e) {
      throw engine::ConfigError(e.what());
    }
  }
}

engine::Scenario build_scenario(const RunOptions& o) {
  engine::Scenario s;
  s.preset = o.gait;
  s.params = engine::preset_params(o.gait);
  if (!o.params_file.empty()) {
    const nlohmann::json j =
        engine::parse_json_input(engine::read_file(o.params_file, "--params"), o.params_file);
    engine::apply_params_json(s.params, j, o.params_file);
  }
  apply_command_line_params(s.params, o);
  for (const RunOptions::FieldFlag& f : o.fields) {
    if (f.option->count() == 0) continue;
    const nlohmann::json v = f.field->kind == engine::FieldKind::flag
                                 ? nlohmann::json(f.on)
                                 : engine::value_from_text(*f.field, f.text);
    f.field->set(s, engine::checked_value(*f.field, v, flag_name(f.field->key)));
  }
  if (!o.schedule.empty()) {
    // atlas:DIR[:GAIT]: a speed command over the atlas's bands, each band's chosen point.
    const bool atlas = o.schedule.rfind("atlas:", 0) == 0;
    s.schedule =
        engine::schedule_from_json(atlas ? search::atlas_schedule_argument(o.schedule.substr(6), s.duration)
                                         : engine::schedule_argument(o.schedule),
                                   s.params, "--schedule");
    // A segment's preset replaces the parameters wholesale; what the command line sets holds in every one.
    for (gaits::ScheduleSegment& seg : s.schedule.segments) apply_command_line_params(seg.params, o);
    gaits::validate(s.schedule);
    s.params = s.schedule.segments[0].params;
  }
  engine::validate(s);
  engine::require_push_within_run(s);
  return s;
}

std::string fmt(const std::optional<double>& v, const char* f = "%.3f") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

// Mean and sample standard deviation, as the replicate statistics compute them.
engine::ReplicateStats spread_of(const std::vector<double>& v) {
  return engine::replicate_stats(v, std::vector<bool>(v.size(), false), engine::ScoreKind::mean);
}

// Where the summary a person reads goes: standard output, or standard error when --json - takes standard
// output, so that what a pipe reads is the JSON alone.
std::FILE* text_stream(const RunOptions& o) {
  return o.json_file == "-" ? stderr : stdout;
}

// The schedule's segments over the runs: speed and CoT of the runs that stood through the segment, falls in
// it (and in its switch), and the gait the phases settled into.
void print_segments(std::FILE* out, const std::vector<engine::RunResult>& runs) {
  std::size_t n_segments = 0;
  for (const engine::RunResult& r : runs) n_segments = std::max(n_segments, r.segments.size());
  std::fprintf(out, "  %-3s %-10s %6s %6s %7s  %-15s %-13s %8s %5s %6s  %s\n", "seg", "label", "t [s]", "to",
               "v_cmd", "v_forward [m/s]", "CoT", "standing", "falls", "switch", "phases settled into");
  std::vector<bool> fallen(runs.size(), false);
  for (std::size_t k = 0; k < n_segments; ++k) {
    std::vector<double> v, cot;
    int falls = 0, in_switch = 0;
    std::map<std::string, int> nearest;
    const engine::SegmentResult* first = nullptr;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (k >= runs[i].segments.size()) continue;
      const engine::SegmentResult& seg = runs[i].segments[k];
      if (!first) first = &seg;
      falls += seg.fell ? 1 : 0;
      in_switch += seg.fell_in_switch ? 1 : 0;
      fallen[i] = fallen[i] || seg.fell;
      if (!seg.nearest_gait.empty()) ++nearest[seg.nearest_gait];
      if (fallen[i]) continue;
      v.push_back(seg.v_forward);
      if (seg.cot) cot.push_back(*seg.cot);
    }
    if (!first) break;
    std::string settled;
    for (const auto& [g, c] : nearest) settled += (settled.empty() ? "" : ", ") + g + " " + std::to_string(c);
    char vbuf[40], cbuf[40];
    const engine::ReplicateStats vs = spread_of(v), cs = spread_of(cot);
    std::snprintf(vbuf, sizeof vbuf,
                  v.empty()         ? "-"
                  : runs.size() > 1 ? "%.3f ± %.3f"
                                    : "%.3f",
                  vs.mean, vs.std_dev);
    std::snprintf(cbuf, sizeof cbuf,
                  cot.empty()       ? "-"
                  : runs.size() > 1 ? "%.2f ± %.2f"
                                    : "%.2f",
                  cs.mean, cs.std_dev);
    std::fprintf(out, "  %-3zu %-10s %6.2f %6.2f %7s  %-15s %-13s %8zu %5d %6d  %s\n", k,
                 first->label.c_str(), first->t_start, first->t_end, fmt(first->v_command).c_str(), vbuf,
                 cbuf, v.size(), falls, in_switch, settled.empty() ? "-" : settled.c_str());
  }
}

int execute_replicates(const RunOptions& o, const engine::Scenario& base, const sim::A1Model& model) {
  std::FILE* const out = text_stream(o);
  std::vector<engine::Scenario> scenarios;
  for (int k = 0; k < o.replicates; ++k) {
    engine::Scenario s = base;
    s.replicate = base.replicate + static_cast<std::uint64_t>(k);
    scenarios.push_back(s);
  }
  engine::Scheduler scheduler(o.threads);
  const std::vector<engine::RunResult> runs = scheduler.run_batch(model, scenarios);
  int finished = 0, fallen = 0, failed = 0;
  std::vector<double> v, cot;
  for (const engine::RunResult& r : runs) {
    finished += r.status == engine::RunStatus::finished ? 1 : 0;
    fallen += r.status == engine::RunStatus::fallen ? 1 : 0;
    failed += r.status == engine::RunStatus::failed ? 1 : 0;
    v.push_back(r.v_base);
    if (r.cot) cot.push_back(*r.cot);
  }
  std::fprintf(
      out,
      "%s, %s PD, %s, %.1f s, %d replicates (from %llu): %d finished, %d fallen, %d failed: no fall in "
      "%.0f %%\n",
      o.schedule.empty() ? o.gait.c_str() : ("schedule " + o.schedule).c_str(),
      std::string(engine::name_of(base.params.controller)).c_str(),
      std::string(engine::name_of(base.backend)).c_str(), base.duration, o.replicates,
      static_cast<unsigned long long>(base.replicate), finished, fallen, failed,
      100.0 * finished / o.replicates);
  const engine::ReplicateStats vs = spread_of(v), cs = spread_of(cot);
  std::fprintf(out, "  v_base %.3f ± %.3f m/s  CoT %.3f ± %.3f (mean ± sd over replicates)\n", vs.mean,
               vs.std_dev, cs.mean, cs.std_dev);
  for (const engine::RunResult& r : runs)
    if (r.status == engine::RunStatus::failed)
      std::fprintf(out, "  replicate failed: %s\n", r.failure.c_str());
  if (!base.schedule.empty()) print_segments(out, runs);
  if (!o.json_file.empty()) {
    nlohmann::json results = nlohmann::json::array();
    for (const engine::RunResult& r : runs) results.push_back(engine::to_json(r));
    const nlohmann::json j = {
        {"scenario", engine::to_json(base)}, {"replicates", o.replicates}, {"results", results}};
    engine::write_file(o.json_file, j.dump(2) + '\n');
  }
  return failed > 0 ? kExitFailure : kExitOk;
}

// Every file the run reads or writes is checked before it starts (exit 2).
void check_files(const RunOptions& o) {
  if (!o.params_file.empty()) engine::require_input_file(o.params_file, "--params");
  if (!o.model_file.empty()) engine::require_input_file(o.model_file, "--model", engine::kMaxModelBytes);
  if (!o.trace_file.empty()) engine::require_output_file(o.trace_file, "--trace");
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  if (o.replicates > 1 && (!o.trace_file.empty() || !o.replay_file.empty()))
    throw engine::ConfigError("--trace and --replay record one run; got --replicates " +
                              std::to_string(o.replicates) + " (drop one, or pick a run with --replicate K)");
  if (!o.replay_file.empty()) {
    engine::require_output_file(o.replay_file, "--replay");
    if (!reports::replay_pages_available())
      throw engine::ConfigError("--replay: this gaitsweep was built without three.js (Debian libjs-three)");
  }
}

int execute(const RunOptions& o) {
  check_files(o);
  const engine::Scenario s = build_scenario(o);
  const sim::InertiaMode inertia = engine::parse_enum<sim::InertiaMode>("inertia", o.inertia);
  const sim::A1Model model =
      o.model_file.empty() ? sim::default_a1_model(inertia) : sim::load_a1_model(o.model_file, inertia);

  // The trace goes to its file, or (for --replay alone) into memory.
  std::optional<engine::OutputFile> trace_out;
  std::ostringstream trace_text;
  std::unique_ptr<engine::TraceWriter> trace;
  if (!o.trace_file.empty()) {
    trace_out.emplace(o.trace_file);
    trace = std::make_unique<engine::TraceWriter>(trace_out->stream(), o.trace_every);
  } else if (!o.replay_file.empty()) {
    trace = std::make_unique<engine::TraceWriter>(trace_text, o.trace_every);
  }
  if (o.replicates > 1) return execute_replicates(o, s, model);
  const engine::RunResult r = engine::run_scenario(model, s, trace.get());
  if (trace_out) trace_out->commit();
  std::FILE* const out = text_stream(o);

  std::fprintf(out, "%s, %s PD%s, %s, %s, %.1f s: %s\n",
               o.schedule.empty() ? o.gait.c_str() : ("schedule " + o.schedule).c_str(),
               std::string(engine::name_of(s.params.controller)).c_str(),
               s.params.k_att > 0 || s.params.d_att > 0 || s.params.heading_control ? " + VMC" : "",
               std::string(engine::name_of(s.params.foot.direction)).c_str(),
               std::string(engine::name_of(s.backend)).c_str(), r.t_end,
               std::string(engine::name_of(r.status)).c_str());
  if (r.status == engine::RunStatus::failed) std::fprintf(out, "  failure: %s\n", r.failure.c_str());
  std::fprintf(out, "  v_base %.3f m/s  forward %.3f m  drift %.3f m  yaw %.3f rad\n", r.v_base,
               r.displacement_x, r.displacement_y, r.final_yaw);
  std::fprintf(out, "  CoT %s  duty cycle T %s s  duty ratio D %s  objective %.2f\n", fmt(r.cot).c_str(),
               fmt(r.period_T).c_str(), fmt(r.duty_ratio).c_str(), r.objective);
  if (r.fallen) std::fprintf(out, "  fell at t = %.3f s (framework rule)\n", *r.fall_time);
  if (!r.segments.empty()) print_segments(out, std::vector<engine::RunResult>{r});

  if (!o.json_file.empty()) {
    nlohmann::json j = {{"scenario", engine::to_json(s)}, {"result", engine::to_json(r)}};
    engine::write_file(o.json_file, j.dump(2) + '\n');
  }
  if (!o.replay_file.empty()) {
    std::istringstream text(o.trace_file.empty() ? trace_text.str() : std::string());
    const reports::Trace t = o.trace_file.empty() ? reports::read_trace(text, "the run's trace")
                                                  : reports::read_trace(o.trace_file);
    reports::ReplayOptions options;
    options.title = "gaitsweep replay: " + o.gait;
    options.meta = replay_meta(s, r);
    reports::write_replay_page(o.replay_file, t, model, engine::world_config(s).terrain, options);
    std::fprintf(out, "  wrote %s\n", o.replay_file.c_str());
  }
  return r.status == engine::RunStatus::failed ? kExitFailure : kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one scenario and measure it as the seed does");
  cmd->add_option(
         "--gait", o->gait,
         "preset: trot, walk, bound, pace, pronk, gallop, or GAIT/VARIANT (grid-best, hand, fast, slow)")
      ->capture_default_str();
  cmd->add_option("--controller", o->controller,
                  engine::accepted_names<gaits::ControllerKind>(" | ") + " (default: the preset's)");
  cmd->add_option("--vmc-attitude", o->vmc_attitude, "attitude VMC stiffness k_att [N/m] (seed: 80)");
  cmd->add_option("--vmc-damping", o->vmc_damping,
                  "attitude VMC damper d_att [N s/m] in parallel with the springs (our extension; try 100)");
  cmd->add_option("--heading", o->heading, "heading VMC target yaw psi_target [rad]");
  cmd->add_option("--direction", o->direction, engine::accepted_names<gaits::Direction>(" | "));
  cmd->add_option(
      "--dir-alpha", o->alpha,
      "eq. 11 forward weight dir_alpha in [-1, 1] (diagonal; not the Hopf alpha, which is --set alpha=)");
  cmd->add_option("--dir-beta", o->beta, "eq. 11 lateral weight dir_beta in [-1, 1] (diagonal; +1 = left)");
  const engine::Scenario defaults;
  o->fields.reserve(engine::scenario_fields().size());  // CLI11 keeps references into it
  for (const engine::ScenarioField& f : engine::scenario_fields()) {
    if (!f.cli) continue;
    o->fields.push_back({&f, nullptr, {}, false});
    RunOptions::FieldFlag& flag = o->fields.back();
    const std::string help =
        std::string(f.help) + (f.unit.empty() || f.unit == "-" ? "" : " [" + std::string(f.unit) + "]");
    if (f.kind == engine::FieldKind::flag) {
      flag.option = cmd->add_flag(flag_name(f.key), flag.on, help);
    } else {
      const nlohmann::json d = f.get(defaults);
      flag.option = cmd->add_option(flag_name(f.key), flag.text,
                                    help + "; accepted: " + gaits::accepted_values(f) + " (default: " +
                                        (d.is_string() ? d.get<std::string>() : d.dump()) + ")");
    }
  }
  cmd->add_option("--set", o->sets,
                  "override a parameter, name=value (repeatable; e.g. g_c=0.05, omega_swing=16pi)");
  cmd->add_option("--params", o->params_file, "JSON file of parameters applied on top of the preset");
  cmd->add_option(
      "--schedule", o->schedule,
      "gait transitions on command: a schedule JSON file, or a shipped one (" +
          [] {
            std::string n;
            for (const std::string& s : engine::schedule_names()) n += (n.empty() ? "" : ", ") + s;
            return n;
          }() +
          "), or atlas:DIR (a speed ramp over an atlas's bands, each its cheapest gait's point) or "
          "atlas:DIR:GAIT (the same ramp, that gait's points)");
  cmd->add_option("--replicates", o->replicates,
                  "run N replicates (independent CPG starts, from --replicate on) and print their spread")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads for --replicates (0: every core)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  cmd->add_option("--trace", o->trace_file, "write a per-step CSV trace");
  cmd->add_option("--trace-every", o->trace_every, "write every k-th step to the trace")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option(
      "--json", o->json_file,
      "write the scenario and every metric as JSON (- for standard output; the summary then goes to "
      "standard error)");
  cmd->add_option("--replay", o->replay_file, "write a 3D replay page of the run (see gaitsweep replay)");
  cmd->add_option("--model", o->model_file, "URDF of the robot (default: the shipped sim/models/a1.urdf)");
  cmd->add_option(
         "--inertia", o->inertia,
         "pybullet (PyBullet's rule: AABB boxes, a lone shape at the COM its own inertia) | urdf (the "
         "file's tensors) | aabb (AABB boxes for every link: gaitsweep 0.1)")
      ->check(CLI::IsMember(engine::name_list<sim::InertiaMode>()))
      ->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = execute(*o); });
}

}  // namespace gaitsweep::cli
