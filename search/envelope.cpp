#include "search/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/folder_settings.hpp"
#include "engine/json_input.hpp"
#include "engine/presets.hpp"
#include "engine/records/results_log.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::search {
namespace {

using nlohmann::json;

std::string level_key(const std::string& gait, Disturbance d, double level) {
  return gait + "|" + std::string(engine::name_of(d)) + "|" + json(level).dump();
}

double grid_level(const DisturbanceRange& r, int i, int grid) {
  return r.easy + (r.hard - r.easy) * static_cast<double>(i) / static_cast<double>(grid - 1);
}

// Where a cell stands: its grid levels still to run, or its next bisection level, or done.
struct CellState {
  int grid_done = 0;
  int bisections_done = 0;
};

// Sets the cell's verdict and bracket from its grid levels (called once the grid is complete).
void judge_grid(EnvelopeCell& c) {
  const std::vector<LevelResult> curve = c.curve();
  if (curve.front().fall_rate() >= 0.5) {
    c.verdict = EnvelopeCell::Verdict::falls_undisturbed;
    return;
  }
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (curve[i].fall_rate() >= 0.5) {
      c.verdict = EnvelopeCell::Verdict::crossed;
      c.bracket = std::make_pair(curve[i - 1].level, curve[i].level);
      return;
    }
  c.verdict = EnvelopeCell::Verdict::holds_throughout;
}

}  // namespace

DisturbanceRange default_range(Disturbance d) {
  switch (d) {
    case Disturbance::payload:
      return {0.0, 16.0, "kg", "payload"};
    case Disturbance::friction:
      return {1.0, 0.05, "-", "friction"};
    case Disturbance::box_height:
      return {0.005, 0.15, "m", "box_height"};
    case Disturbance::push:
      return {0.0, 40.0, "N s", "push.impulse"};
  }
  return {};
}

engine::Scenario envelope_scenario(const engine::Scenario& base, const std::string& gait, Disturbance d,
                                   double level, int replicate) {
  engine::Scenario s = base;
  s.preset = gait;
  s.params = engine::preset_params(gait);
  s.seed = base.seed + static_cast<std::uint64_t>(replicate);
  s.replicate = 0;
  s.stop_on_fall = true;
  switch (d) {
    case Disturbance::payload:
      s.payload_mass = level;
      break;
    case Disturbance::friction:
      s.ground_friction = level;
      break;
    case Disturbance::box_height:
      s.terrain = engine::TerrainKind::boxes;
      s.box_height = level;
      break;
    case Disturbance::push:
      s.push.impulse = level;
      break;
  }
  return s;
}

namespace {

// A levels.jsonl line as this envelope's level (its key and result), every field checked; otherwise empty,
// with `why` naming the field, its value and what is accepted.
std::optional<std::pair<std::string, LevelResult>> level_from_json(const json& line, const EnvelopeSpec& spec,
                                                                   std::string& why) {
  auto bad = [&](const std::string& field, const std::string& accepted) {
    why = field + " = " + (line.is_object() && line.contains(field) ? line[field].dump() : "(missing)") +
          "; accepted: " + accepted;
    return std::nullopt;
  };
  if (!line.is_object()) {
    why = "not a level (a JSON object)";
    return std::nullopt;
  }
  const json gait = line.value("gait", json());
  if (!gait.is_string() ||
      std::find(spec.gaits.begin(), spec.gaits.end(), gait.get<std::string>()) == spec.gaits.end())
    return bad("gait", "one of this envelope's gaits");
  const json vary = line.value("vary", json());
  const std::optional<Disturbance> d =
      vary.is_string() ? engine::find_enum<Disturbance>(vary.get<std::string>()) : std::nullopt;
  const auto k = d ? std::find(spec.vary.begin(), spec.vary.end(), *d) : spec.vary.end();
  if (k == spec.vary.end()) return bad("vary", "one of this envelope's --vary");
  const DisturbanceRange& range = spec.ranges[static_cast<std::size_t>(k - spec.vary.begin())];
  const json level = line.value("level", json());
  const double lo = std::min(range.easy, range.hard), hi = std::max(range.easy, range.hard);
  if (!level.is_number() || !(level.get<double>() >= lo && level.get<double>() <= hi))
    return bad("level", "a number from " + json(lo).dump() + " to " + json(hi).dump());
  auto count = [&](const char* field, int most) -> std::optional<int> {
    const json v = line.value(field, json());
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > most)
      return std::nullopt;
    return static_cast<int>(v.get<std::int64_t>());
  };
  LevelResult r;
  r.level = level.get<double>();
  if (const json runs = line.value("runs", json());
      !runs.is_number_integer() || runs.get<std::int64_t>() != spec.replicates)
    return bad("runs", "this envelope's --replicates, " + std::to_string(spec.replicates));
  r.runs = spec.replicates;
  const std::optional<int> falls = count("falls", r.runs);
  if (!falls) return bad("falls", "a whole number from 0 to runs, " + std::to_string(r.runs));
  r.falls = *falls;
  const std::optional<int> failed = count("failed", r.falls);
  if (!failed) return bad("failed", "a whole number from 0 to falls, " + std::to_string(r.falls));
  r.failed = *failed;
  const json v = line.value("v_mean", json());
  if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 100)
    return bad("v_mean", "a speed in m/s, |v_mean| <= 100");
  r.v_mean = v.get<double>();
  return std::make_pair(level_key(gait.get<std::string>(), *d, r.level), r);
}

}  // namespace

ResumedLevels resumed_levels(std::string_view text, const EnvelopeSpec& spec, const std::string& file) {
  ResumedLevels out;
  out.rejected = engine::for_each_json_line(text, file, [&](const json& line) -> std::optional<std::string> {
    std::string why;
    std::optional<std::pair<std::string, LevelResult>> level = level_from_json(line, spec, why);
    if (!level) return why;
    out.done.insert_or_assign(level->first, level->second);
    return std::nullopt;
  });
  return out;
}

void validate(const EnvelopeSpec& spec) {
  if (spec.gaits.empty()) throw engine::ConfigError("--gait: no gaits given; accepted: the presets");
  for (const std::string& g : spec.gaits) {
    try {
      (void)engine::preset_params(g);
    } catch (const std::invalid_argument& e) {
      throw engine::ConfigError("--gait " + g + ": " + e.what());  // names the known presets
    }
  }
  if (spec.vary.empty())
    throw engine::ConfigError("--vary: nothing to vary; accepted: " + engine::accepted_names<Disturbance>());
  if (spec.ranges.size() != spec.vary.size()) throw engine::ConfigError("envelope: one range per --vary");
  if (!spec.base.schedule.empty())
    throw engine::ConfigError(
        "--base has a schedule; an envelope runs each gait on its own (drop \"schedule\")");
  if (spec.replicates < 2)
    throw engine::ConfigError("--replicates = " + std::to_string(spec.replicates) +
                              " is out of range; a fall rate needs at least 2 replicates per level");
  if (spec.grid < 2)
    throw engine::ConfigError("--grid = " + std::to_string(spec.grid) + " is out of range; expected >= 2");
  if (spec.bisections < 0 || spec.bisections > 30)
    throw engine::ConfigError("--bisections = " + std::to_string(spec.bisections) +
                              " is out of range; expected 0 <= bisections <= 30");
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    // Every level must be a valid scenario: check the two ends.
    for (double level : {spec.ranges[k].easy, spec.ranges[k].hard}) {
      try {
        engine::validate(envelope_scenario(spec.base, spec.gaits[0], spec.vary[k], level, 0));
      } catch (const std::invalid_argument& e) {
        throw engine::ConfigError("--vary " + std::string(engine::name_of(spec.vary[k])) + " level " +
                                  json(level).dump() + ": " + e.what());
      }
    }
    if (spec.vary[k] == Disturbance::push) {
      // "Holds" means the robot did not fall after the push: the run must leave it time to.
      const engine::Scenario pushed = envelope_scenario(spec.base, spec.gaits[0], spec.vary[k], 1.0, 0);
      const double end = pushed.push.time + pushed.push.duration;
      if (pushed.duration < end + kAfterPush) {
        std::ostringstream o;
        o << "--vary push: the push ends at " << end << " s (push.time + push.duration) and the run at "
          << pushed.duration << " s; accepted: runs at least " << kAfterPush
          << " s longer than the push, so that a fall it causes is seen (a longer --duration or an "
             "earlier push.time)";
        throw engine::ConfigError(o.str());
      }
    }
    if (spec.ranges[k].easy == spec.ranges[k].hard)
      throw engine::ConfigError("--vary " + std::string(engine::name_of(spec.vary[k])) +
                                ": the range's two ends are equal");
  }
  for (const std::string& g : spec.gaits) {
    const engine::Scenario s = envelope_scenario(spec.base, g, spec.vary[0], spec.ranges[0].easy, 0);
    engine::validate(s);
    engine::require_push_within_run(s);  // a push of the --base
  }
}

json to_json(const EnvelopeSpec& spec) {
  json vary = json::array();
  for (std::size_t k = 0; k < spec.vary.size(); ++k)
    vary.push_back({{"name", engine::name_of(spec.vary[k])},
                    {"easy", spec.ranges[k].easy},
                    {"hard", spec.ranges[k].hard},
                    {"unit", spec.ranges[k].unit}});
  json base = engine::to_json(spec.base);
  base.erase("preset");
  base.erase("params");
  return {{"gaits", spec.gaits},           {"vary", vary},
          {"replicates", spec.replicates}, {"grid", spec.grid},
          {"bisections", spec.bisections}, {"base", base}};
}

namespace {

// A level a cell asks for next.
struct Pending {
  std::size_t cell;
  double level;
};

// Every cell's next levels: the rest of its grid, or its next bisection; none when all are done.
std::vector<Pending> pending_levels(const EnvelopeSpec& spec, const EnvelopeResult& result,
                                    const std::vector<CellState>& state) {
  std::vector<Pending> pending;
  for (std::size_t i = 0; i < result.cells.size(); ++i) {
    const EnvelopeCell& c = result.cells[i];
    const CellState& st = state[i];
    if (st.grid_done < spec.grid) {
      for (int g = st.grid_done; g < spec.grid; ++g)
        pending.push_back({i, grid_level(c.range, g, spec.grid)});
    } else if (c.bracket && st.bisections_done < spec.bisections) {
      pending.push_back({i, 0.5 * (c.bracket->first + c.bracket->second)});
    }
  }
  return pending;
}

// A level's replicates counted: runs, falls (a failed run counts as one), failures, the survivors' speed.
LevelResult level_of(double level, const engine::RunResult* runs, int replicates) {
  LevelResult r;
  r.level = level;
  for (int k = 0; k < replicates; ++k) {
    const engine::RunResult& run = runs[k];
    ++r.runs;
    const bool failed = run.status == engine::RunStatus::failed;
    r.failed += failed ? 1 : 0;
    r.falls += failed || run.status == engine::RunStatus::fallen ? 1 : 0;
    if (run.status == engine::RunStatus::finished) r.v_mean += run.v_base;
  }
  if (r.falls < r.runs) r.v_mean /= r.runs - r.falls;
  return r;
}

// The levels run in chunks, each chunk logged as it finishes; their results in the order of `to_run`.
std::vector<LevelResult> run_levels(const EnvelopeSpec& spec, const sim::A1Model& model,
                                    engine::Scheduler& scheduler, engine::ResultsLog& log,
                                    const std::vector<Pending>& to_run, EnvelopeResult& result) {
  const std::size_t chunk_levels = static_cast<std::size_t>(std::max(1, 2 * scheduler.threads()));
  std::vector<LevelResult> out;
  for (std::size_t from = 0; from < to_run.size(); from += chunk_levels) {
    const std::size_t to = std::min(to_run.size(), from + chunk_levels);
    std::vector<engine::Scenario> scenarios;
    for (std::size_t p = from; p < to; ++p)
      for (int k = 0; k < spec.replicates; ++k)
        scenarios.push_back(envelope_scenario(spec.base, result.cells[to_run[p].cell].gait,
                                              result.cells[to_run[p].cell].vary, to_run[p].level, k));
    const std::vector<engine::RunResult> runs = scheduler.run_batch(model, scenarios);
    result.runs_simulated += static_cast<long>(runs.size());
    std::vector<std::string> lines;
    for (std::size_t p = from; p < to; ++p) {
      const LevelResult r = level_of(
          to_run[p].level, &runs[(p - from) * static_cast<std::size_t>(spec.replicates)], spec.replicates);
      const EnvelopeCell& c = result.cells[to_run[p].cell];
      lines.push_back(json{
          {"gait", c.gait},
          {"vary", engine::name_of(c.vary)},
          {"level", r.level},
          {"runs", r.runs},
          {"falls", r.falls},
          {"failed", r.failed},
          {"v_mean",
           r.v_mean}}.dump());
      out.push_back(r);
    }
    log.append(lines);
  }
  return out;
}

// A level's result folded into its cell: a grid level (the verdict once the grid is complete), or a
// bisection that narrows the bracket.
void fold_level(const EnvelopeSpec& spec, EnvelopeCell& c, CellState& st, const LevelResult& r) {
  c.levels.push_back(r);
  if (st.grid_done < spec.grid) {
    if (++st.grid_done == spec.grid) judge_grid(c);
  } else {
    ++st.bisections_done;
    if (r.fall_rate() >= 0.5)
      c.bracket->second = r.level;
    else
      c.bracket->first = r.level;
  }
}

}  // namespace

EnvelopeResult run_envelope(const EnvelopeSpec& spec, const sim::A1Model& model, engine::Scheduler& scheduler,
                            const std::filesystem::path& dir) {
  validate(spec);
  engine::require_output_folder(dir, "--out");
  std::filesystem::create_directories(dir);
  engine::refuse_foreign_files(dir, {".gaitsweep.lock", "envelope.json", "levels.jsonl"});
  engine::refuse_other_kind(dir, engine::FolderKind::envelope, "envelope");
  const engine::FolderLock lock(dir);
  engine::claim_settings_file(dir / "envelope.json", to_json(spec), "envelope");

  // What an earlier invocation finished: every line checked, a bad one named and its level run again.
  EnvelopeResult result;
  const std::filesystem::path levels_file = dir / "levels.jsonl";
  std::map<std::string, LevelResult> done;
  if (std::filesystem::exists(levels_file)) {
    ResumedLevels resumed =
        resumed_levels(engine::read_file(levels_file, "levels.jsonl"), spec, levels_file.string());
    done = std::move(resumed.done);
    result.rejected = std::move(resumed.rejected);
  }
  engine::ResultsLog log(dir / "levels.jsonl");

  std::vector<CellState> state;
  for (const std::string& g : spec.gaits)
    for (std::size_t k = 0; k < spec.vary.size(); ++k) {
      EnvelopeCell c;
      c.gait = g;
      c.vary = spec.vary[k];
      c.range = spec.ranges[k];
      result.cells.push_back(c);
      state.emplace_back();
    }

  for (;;) {
    const std::vector<Pending> pending = pending_levels(spec, result, state);
    if (pending.empty()) break;
    // Resumed levels first, then the rest.
    std::vector<std::pair<Pending, LevelResult>> finished;
    std::vector<Pending> to_run;
    for (const Pending& p : pending) {
      const auto it = done.find(level_key(result.cells[p.cell].gait, result.cells[p.cell].vary, p.level));
      if (it != done.end()) {
        finished.emplace_back(p, it->second);
        ++result.levels_resumed;
      } else {
        to_run.push_back(p);
      }
    }
    const std::vector<LevelResult> ran = run_levels(spec, model, scheduler, log, to_run, result);
    for (std::size_t k = 0; k < ran.size(); ++k) finished.emplace_back(to_run[k], ran[k]);
    // Fold the results into the cells, in the order they were asked for.
    std::stable_sort(finished.begin(), finished.end(),
                     [](const auto& a, const auto& b) { return a.first.cell < b.first.cell; });
    for (const auto& [p, r] : finished) fold_level(spec, result.cells[p.cell], state[p.cell], r);
  }
  return result;
}

}  // namespace gaitsweep::search
