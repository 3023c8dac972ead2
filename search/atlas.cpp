#include "search/atlas.hpp"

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
#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "engine/schedule_json.hpp"
#include "engine/scheduler.hpp"
#include "engine/whole_number.hpp"
#include "gaits/gait_params.hpp"
#include "search/candidate.hpp"
#include "search/record_filter.hpp"
#include "search/sweep.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::search {

using engine::AtlasCell;
using engine::AtlasEstimate;
using engine::AtlasPoint;
using engine::AtlasSample;
using engine::AtlasSettings;
using nlohmann::json;

namespace {

// The speed ramp's replicates: starts of their own, apart from the fresh and hold-out ones.
constexpr std::uint64_t kRampReplicates = engine::kFreshReplicates + 250'000;

constexpr const char* kStages[] = {"transfer", "fresh", "holdout", "preset", "check", "ramp"};

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

bool in_band(double v, const AtlasCell& c) {
  return v >= c.v_lo && v < c.v_hi;
}

bool keeps_falls(const AtlasEstimate& e, const AtlasSettings& s) {
  return e.measured > 0 && e.fall_rate() <= s.max_fall_rate + 1e-12;
}

}  // namespace

void validate(const AtlasSpec& spec) {
  const SearchSpec& s = spec.screen;
  if (!s.fixed_points() || s.adaptive())
    throw engine::ConfigError(
        "atlas screen: the sampler must be a fixed design (grid, random or lhs) without race, halving or "
        "refine; the atlas's own stages re-run the contenders");
  if (s.validate)
    throw engine::ConfigError(
        "atlas screen: \"validate\" must be false; the atlas validates its cells on fresh replicates itself");
  for (const Dimension& d : s.dimensions)
    if (!d.labels.empty())
      throw engine::ConfigError("atlas screen: dimension " + d.name +
                                " takes names; accepted: numeric dimensions (gait parameters, numeric "
                                "scenario fields)");
  const AtlasSettings& a = spec.settings;
  if (!(a.band_width > 0.0 && a.band_width <= 10.0))
    throw engine::ConfigError("--band = " + number_text(a.band_width) +
                              " is out of range; accepted: 0 < band <= 10 [m/s]");
  if (a.contenders < 1 || a.contenders > 1000)
    throw engine::ConfigError("--contenders = " + std::to_string(a.contenders) +
                              " is out of range; accepted: 1 to 1000");
  if (a.fresh < 2 || a.fresh > 100000)
    throw engine::ConfigError("--fresh = " + std::to_string(a.fresh) +
                              " is out of range; accepted: 2 to 100000 (a standard error needs two runs)");
  if (a.holdout < 2 || a.holdout > 100000)
    throw engine::ConfigError("--holdout = " + std::to_string(a.holdout) +
                              " is out of range; accepted: 2 to 100000 (a standard error needs two runs)");
  if (!(a.max_fall_rate >= 0.0 && a.max_fall_rate < 1.0))
    throw engine::ConfigError("--max-fall-rate = " + number_text(a.max_fall_rate) +
                              " is out of range; accepted: 0 <= max-fall-rate < 1");
  if (a.ramp_replicates < 0 || a.ramp_replicates > 100000)
    throw engine::ConfigError("--ramp-replicates = " + std::to_string(a.ramp_replicates) +
                              " is out of range; accepted: 0 (none) to 100000");
  if (!(a.ramp_seconds_per_band >= 0.1 && a.ramp_seconds_per_band <= 600))
    throw engine::ConfigError("--ramp-seconds = " + number_text(a.ramp_seconds_per_band) +
                              " is out of range; accepted: 0.1 to 600 [s]");
  if (a.front_popsize != 0 && (a.front_popsize < 4 || a.front_popsize > 10000 || a.front_popsize % 2))
    throw engine::ConfigError(
        "--front-popsize = " + std::to_string(a.front_popsize) +
        " is out of range; accepted: 0 (no front stage) or an even number from 4 to 10000");
  if (a.front_generations < 0 || a.front_generations > 10000)
    throw engine::ConfigError("--front-generations = " + std::to_string(a.front_generations) +
                              " is out of range; accepted: 0 to 10000");
  if (a.front_replicates < 1 || a.front_replicates > 1000)
    throw engine::ConfigError("--front-replicates = " + std::to_string(a.front_replicates) +
                              " is out of range; accepted: 1 to 1000");
  if (a.transfer < 0 || a.transfer > 100)
    throw engine::ConfigError("--transfer = " + std::to_string(a.transfer) +
                              " is out of range; accepted: 0 (off) to 100 bands");
  if (!(a.confidence > 0.0 && a.confidence < 1.0))
    throw engine::ConfigError("--confidence = " + number_text(a.confidence) +
                              " is out of range; accepted: 0 < confidence < 1");
  if (!a.check_backend.empty()) {
    const sim::Backend b = engine::parse_enum<sim::Backend>("--check-backend", a.check_backend);
    if (b == base_scenario(s, 0).backend)
      throw engine::ConfigError(
          "--check-backend " + a.check_backend +
          " is the screen's own backend; accepted: another one, to re-score the atlas in");
    if (!sim::backend_available(b))
      throw engine::ConfigError("--check-backend " + a.check_backend +
                                ": this build has no such backend (MuJoCo needs Debian's libmujoco-dev at "
                                "build time)");
  }
}

json to_json(const AtlasSpec& spec) {
  return {{"screen", to_json(spec.screen)}, {"settings", engine::to_json(spec.settings)}};
}

int band_of(double v, double width) {
  if (!(v >= 0.0) || !std::isfinite(v)) return -1;
  return static_cast<int>(std::floor(v / width));
}

std::vector<AtlasCell> screen_cells(const std::string& gait, const std::vector<AtlasPoint>& points,
                                    const AtlasSettings& settings) {
  std::map<int, std::vector<AtlasPoint>> by_band;
  for (const AtlasPoint& p : points) {
    if (!keeps_falls(p.screen, settings)) continue;
    const int band = band_of(p.screen.v_mean, settings.band_width);
    if (band >= 0) by_band[band].push_back(p);
  }
  std::vector<AtlasCell> cells;
  for (auto& [band, in] : by_band) {
    std::sort(in.begin(), in.end(), [](const AtlasPoint& a, const AtlasPoint& b) {
      if (a.screen.cot_mean != b.screen.cot_mean) return a.screen.cot_mean < b.screen.cot_mean;
      return a.candidate < b.candidate;
    });
    // The cheapest of the screen (with the moved points) and, apart, the cheapest of the front stage: a
    // point the front stage ran twice with luck never pushes out one run on the screen's replicates.
    std::vector<AtlasPoint> kept;
    int screened = 0, fronted = 0;
    for (AtlasPoint& p : in) {
      int& n = is_front_point(p.candidate) ? fronted : screened;
      if (n < settings.contenders) {
        ++n;
        kept.push_back(std::move(p));
      }
    }
    in = std::move(kept);
    AtlasCell c;
    c.gait = gait;
    c.band = band;
    c.v_lo = band * settings.band_width;
    c.v_hi = (band + 1) * settings.band_width;
    c.contenders = std::move(in);
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<AtlasPoint> transferred_points(const SearchSpec& space, const std::vector<AtlasPoint>& screened,
                                           const AtlasSettings& settings) {
  std::optional<std::size_t> swing, stance;
  for (std::size_t i = 0; i < space.dimensions.size(); ++i) {
    const Dimension& d = space.dimensions[i];
    if (d.discrete() || d.scenario_field) continue;
    if (d.name == "omega_swing") swing = i;
    if (d.name == "omega_stance") stance = i;
  }
  if (settings.transfer == 0 || !swing || !stance) return {};
  AtlasSettings one = settings;
  one.contenders = 1;
  const std::vector<AtlasCell> donors = screen_cells("", screened, one);
  std::vector<AtlasPoint> out;
  for (const AtlasCell& d : donors) {
    const AtlasPoint& donor = d.contenders.front();
    for (int t = std::max(0, d.band - settings.transfer); t <= d.band + settings.transfer; ++t) {
      if (t == d.band) continue;
      const double ratio = (t + 0.5) * settings.band_width / std::max(donor.screen.v_mean, 1e-3);
      AtlasPoint p;
      p.candidate = kTransferIds + (static_cast<std::uint64_t>(t) << 20) + donor.candidate;
      p.from = donor.candidate;
      p.point = donor.point;
      for (const std::size_t i : {*swing, *stance}) {
        const Dimension& dim = space.dimensions[i];
        p.point[i].second = std::clamp(donor.point[i].second * ratio, dim.min, dim.max);
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

void choose(AtlasCell& cell, const AtlasSettings& settings) {
  cell.chosen.reset();
  for (std::size_t i = 0; i < cell.contenders.size(); ++i) {
    const std::optional<AtlasEstimate>& f = cell.contenders[i].fresh;
    if (!f || !keeps_falls(*f, settings) || !in_band(f->v_mean, cell)) continue;
    if (!cell.chosen || f->cot_mean < cell.contenders[*cell.chosen].fresh->cot_mean) cell.chosen = i;
  }
  cell.verdict = AtlasCell::Verdict::none_held;
}

void judge_claim(AtlasCell& cell, const AtlasEstimate& holdout, const AtlasSettings& settings) {
  cell.claim = holdout;
  if (!keeps_falls(holdout, settings))
    cell.verdict = AtlasCell::Verdict::claim_fell;
  else if (!in_band(holdout.v_mean, cell))
    cell.verdict = AtlasCell::Verdict::claim_off_band;
  else
    cell.verdict = AtlasCell::Verdict::holds;
}

void judge_check(AtlasCell& cell, const AtlasEstimate& check, const AtlasSettings& settings) {
  cell.check = check;
  const double z = engine::normal_quantile(settings.confidence);
  cell.engines_agree = cell.claim && keeps_falls(check, settings) && in_band(check.v_mean, cell) &&
                       std::abs(check.cot_mean - cell.claim->cot_mean) <=
                           z * std::hypot(check.cot_std_error, cell.claim->cot_std_error);
}

std::vector<engine::AtlasBand> compare_bands(const std::vector<AtlasCell>& cells,
                                             const AtlasSettings& settings) {
  std::map<int, std::vector<const AtlasCell*>> by_band;
  for (const AtlasCell& c : cells)
    if (c.verdict == AtlasCell::Verdict::holds && c.claim) by_band[c.band].push_back(&c);
  const double z = engine::normal_quantile(settings.confidence);
  std::vector<engine::AtlasBand> bands;
  for (auto& [band, in] : by_band) {
    std::stable_sort(in.begin(), in.end(), [](const AtlasCell* a, const AtlasCell* b) {
      return a->claim->cot_mean < b->claim->cot_mean;
    });
    engine::AtlasBand b;
    b.band = band;
    b.v_lo = in.front()->v_lo;
    b.v_hi = in.front()->v_hi;
    for (const AtlasCell* c : in) b.gaits.push_back(c->gait);
    if (in.size() >= 2) {
      const AtlasEstimate &first = *in[0]->claim, &second = *in[1]->claim;
      b.difference = second.cot_mean - first.cot_mean;
      b.difference_std_error = std::hypot(first.cot_std_error, second.cot_std_error);
      b.separated = *b.difference - z * *b.difference_std_error > 0.0;
    }
    if (!settings.check_backend.empty()) {
      // The check backend's own ranking of the same points, among those whose check kept the fall-rate
      // constraint: two engines differ in the speed a point reaches as in its CoT, so the band is the
      // first engine's; what must agree is which gait's point is cheapest.
      const AtlasCell* cheapest = nullptr;
      for (const AtlasCell* c : in) {
        const bool held = c->check && keeps_falls(*c->check, settings);
        if (held && (!cheapest || c->check->cot_mean < cheapest->check->cot_mean)) cheapest = c;
      }
      if (cheapest) b.check_cheapest = cheapest->gait;
      b.engines_agree = cheapest == in.front();
    }
    bands.push_back(std::move(b));
  }
  return bands;
}

std::vector<engine::AtlasSwitch> gait_switches(const std::vector<engine::AtlasBand>& bands,
                                               const std::vector<AtlasCell>& cells,
                                               const AtlasSettings& settings) {
  const auto claim_of = [&](const std::string& gait, int band) -> const AtlasEstimate* {
    for (const AtlasCell& c : cells)
      if (c.gait == gait && c.band == band && c.verdict == AtlasCell::Verdict::holds) return &*c.claim;
    return nullptr;
  };
  std::vector<engine::AtlasSwitch> out;
  for (std::size_t i = 1; i < bands.size(); ++i) {
    const engine::AtlasBand &lo = bands[i - 1], &hi = bands[i];
    if (hi.band != lo.band + 1 || lo.gaits.front() == hi.gaits.front()) continue;
    engine::AtlasSwitch s;
    s.from_gait = lo.gaits.front();
    s.to_gait = hi.gaits.front();
    s.v_below = (lo.band + 0.5) * settings.band_width;
    s.v_above = (hi.band + 0.5) * settings.band_width;
    // Both gaits in both bands: where the difference of their claims crosses 0, linear in speed.
    const AtlasEstimate *a_lo = claim_of(s.from_gait, lo.band), *b_lo = claim_of(s.to_gait, lo.band);
    const AtlasEstimate *a_hi = claim_of(s.from_gait, hi.band), *b_hi = claim_of(s.to_gait, hi.band);
    if (a_lo && b_lo && a_hi && b_hi) {
      const double d_lo = b_lo->cot_mean - a_lo->cot_mean, d_hi = b_hi->cot_mean - a_hi->cot_mean;
      const double v_lo = 0.5 * (a_lo->v_mean + b_lo->v_mean), v_hi = 0.5 * (a_hi->v_mean + b_hi->v_mean);
      if (d_lo > 0 && d_hi < 0) s.v_cross = v_lo + (v_hi - v_lo) * d_lo / (d_lo - d_hi);
    }
    s.decided =
        lo.separated && hi.separated && lo.engines_agree.value_or(true) && hi.engines_agree.value_or(true);
    out.push_back(std::move(s));
  }
  return out;
}

std::string line_key(const std::string& stage, const std::string& gait, std::uint64_t candidate) {
  return stage + "|" + gait + "|" + std::to_string(candidate);
}

json to_json(const AtlasLine& line) {
  json samples = json::array();
  for (const AtlasSample& s : line.samples) {
    json sample = json::array({s.fell, s.v_forward, s.cot ? json(*s.cot) : json()});
    if (line.stage == "ramp") sample.push_back(s.fell_in_switch);
    samples.push_back(std::move(sample));
  }
  return {{"stage", line.stage}, {"gait", line.gait}, {"candidate", line.candidate}, {"samples", samples}};
}

namespace {

// A cells.jsonl line as this atlas's line, every field checked; otherwise empty, with `why` naming the field,
// its value and what is accepted.
std::optional<AtlasLine> line_from_json(const json& j, const AtlasSpec& spec, std::string& why) {
  auto bad = [&](const std::string& field, const std::string& accepted) {
    why = field + " = " + (j.is_object() && j.contains(field) ? j[field].dump() : "(missing)") +
          "; accepted: " + accepted;
    return std::nullopt;
  };
  if (!j.is_object()) {
    why = "not an atlas line (a JSON object)";
    return std::nullopt;
  }
  AtlasLine line;
  const json stage = j.value("stage", json());
  if (!stage.is_string() || std::none_of(std::begin(kStages), std::end(kStages),
                                         [&](const char* s) { return stage.get<std::string>() == s; }))
    return bad("stage", "transfer, fresh, holdout, preset, check, ramp");
  line.stage = stage.get<std::string>();
  const json gait = j.value("gait", json());
  const bool ramp = line.stage == "ramp";
  if (!gait.is_string() || ((!ramp || gait.get<std::string>() != "atlas") &&
                            std::find(spec.screen.gaits.begin(), spec.screen.gaits.end(),
                                      gait.get<std::string>()) == spec.screen.gaits.end()))
    return bad("gait", ramp ? "atlas or one of this atlas's gaits" : "one of this atlas's gaits");
  line.gait = gait.get<std::string>();
  const std::optional<std::uint64_t> candidate = engine::exact_count(j.value("candidate", json()));
  if (!candidate) return bad("candidate", "a whole number >= 0");
  line.candidate = *candidate;
  const json samples = j.value("samples", json());
  const int expected = line.stage == "fresh"      ? spec.settings.fresh
                       : line.stage == "transfer" ? static_cast<int>(spec.screen.replicates)
                                                  : spec.settings.holdout;
  if (!samples.is_array() || (ramp ? samples.empty() : samples.size() != static_cast<std::size_t>(expected)))
    return bad("samples", ramp ? std::string("an array of the schedule's segments")
                               : "an array of this stage's " + std::to_string(expected) + " runs");
  for (const json& s : samples) {
    const std::size_t fields = ramp ? 4 : 3;
    const bool ok = s.is_array() && s.size() == fields && (!ramp || s[3].is_boolean()) && s[0].is_boolean() &&
                    s[1].is_number() && std::isfinite(s[1].get<double>()) &&
                    std::abs(s[1].get<double>()) <= 100 &&
                    (s[2].is_null() ||
                     (s[2].is_number() && std::isfinite(s[2].get<double>()) && s[2].get<double>() >= 0));
    if (!ok)
      return bad("samples",
                 ramp ? "[fell, v_forward (|v| <= 100 m/s), cot (null or a finite CoT >= 0), "
                        "fell_in_switch] per segment"
                      : "[fell, v_forward (|v| <= 100 m/s), cot (null or a finite CoT >= 0)] per run");
    line.samples.push_back({s[0].get<bool>(), s[1].get<double>(),
                            s[2].is_null() ? std::nullopt : std::optional(s[2].get<double>()),
                            ramp && s[3].get<bool>()});
  }
  return line;
}

}  // namespace

ResumedAtlasLines resumed_atlas_lines(std::string_view text, const AtlasSpec& spec, const std::string& file) {
  ResumedAtlasLines out;
  out.rejected = engine::for_each_json_line(text, file, [&](const json& j) -> std::optional<std::string> {
    std::string why;
    std::optional<AtlasLine> line = line_from_json(j, spec, why);
    if (!line) return why;
    const std::string key = line_key(line->stage, line->gait, line->candidate);
    out.done.insert_or_assign(key, std::move(*line));
    return std::nullopt;
  });
  return out;
}

json atlas_schedule(const engine::Atlas& atlas, const std::string& gait, double duration) {
  if (atlas.bands.empty()) throw engine::ConfigError("the atlas has no band that holds: nothing to schedule");
  std::vector<const AtlasCell*> steps;
  for (const engine::AtlasBand& b : atlas.bands) {
    const std::string& wanted = gait.empty() ? b.gaits.front() : gait;
    for (const AtlasCell& c : atlas.cells)
      if (c.gait == wanted && c.band == b.band && c.verdict == AtlasCell::Verdict::holds) steps.push_back(&c);
  }
  if (steps.empty()) {
    std::string known;
    for (const AtlasCell& c : atlas.cells)
      if (c.verdict == AtlasCell::Verdict::holds && known.find(c.gait) == std::string::npos)
        known += (known.empty() ? "" : ", ") + c.gait;
    throw engine::ConfigError("atlas schedule: " + gait + " has no cell that holds; accepted: " + known);
  }
  const double w = atlas.settings.band_width;
  json gaits = json::array();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const AtlasCell& c = *steps[k];
    json params = json::object();
    for (const auto& [name, value] : c.contenders[*c.chosen].point)
      if (gaits::find_field(gaits::param_table(), name)) params[name] = value;
    std::ostringstream label;
    label << c.gait << " " << c.v_lo << "-" << c.v_hi << " m/s";
    json step = {{"preset", c.gait}, {"params", params}, {"label", label.str()}};
    if (k + 1 < steps.size()) step["up_to"] = steps[k + 1]->v_lo;
    gaits.push_back(step);
  }
  // From the slowest band's lower edge to the fastest's upper one: each band is commanded for the same time,
  // and a switch blends over at most 0.5 s and at most 40 % of it.
  const double v_first = atlas.bands.front().v_lo, v_last = atlas.bands.back().v_hi;
  const double per_band = duration * w / (v_last - v_first);
  return {{"blend", std::min(0.5, 0.4 * per_band)},
          {"speed", json::array({{{"t", 0.0}, {"v", v_first}}, {{"t", duration}, {"v", v_last}}})},
          {"gaits", gaits}};
}

json atlas_schedule_argument(const std::string& argument, double duration) {
  // DIR, or DIR:GAIT where GAIT is one of the atlas's gaits.
  std::filesystem::path dir = argument;
  std::string gait;
  const auto read = [](const std::filesystem::path& d) {
    const std::filesystem::path file = d / "atlas.json";
    engine::require_input_file(file.string(), "--schedule atlas:");
    return engine::atlas_from_json(
        engine::parse_json_input(engine::read_file(file, "atlas.json"), file.string()), file.string());
  };
  const std::size_t colon = argument.rfind(':');
  if (!std::filesystem::exists(dir / "atlas.json") && colon != std::string::npos) {
    dir = argument.substr(0, colon);
    gait = argument.substr(colon + 1);
  }
  return atlas_schedule(read(dir), gait, duration);
}

namespace {

AtlasSample sample_of(const engine::RunResult& r) {
  return {r.status != engine::RunStatus::finished || r.fallen_eq18, r.v_forward, r.cot};
}

// One line's worth of runs: a contender's fresh replicates, the chosen point's hold-out, a preset's runs.
struct Job {
  std::string stage;
  std::string gait;  ///< a gait of the atlas; a ramp's schedule ("atlas" or a gait)
  std::uint64_t candidate = 0;
  std::vector<engine::Scenario> scenarios;
  /// A ramp's one run: a sample per segment of its schedule and one of the whole run (this many) instead of
  /// one per run.
  std::size_t segments = 0;
};

// A schedule's run, segment by segment: whether the fall came in it, its speed and CoT, and whether in a
// switch (a segment the run never reached, as it fell before, counts as fallen); then the whole run.
std::vector<AtlasSample> segment_samples(const engine::RunResult& r, std::size_t segments) {
  std::vector<AtlasSample> out;
  bool fallen = false;
  for (std::size_t k = 0; k < segments; ++k) {
    if (k < r.segments.size() && !fallen) {
      const engine::SegmentResult& g = r.segments[k];
      fallen = g.fell;
      out.push_back({g.fell, g.v_forward, g.cot, g.fell_in_switch});
    } else {
      out.push_back({true, 0.0, std::nullopt, false});
    }
  }
  out.push_back(sample_of(r));  // and the whole run
  return out;
}

// The screen's points per gait, from its log (every record the screen's filter accepts, in index order).
std::vector<std::vector<AtlasPoint>> screened_points(const SearchSpec& spec,
                                                     const std::filesystem::path& log) {
  std::vector<std::map<std::uint64_t, std::pair<AtlasPoint, std::vector<AtlasSample>>>> by_gait(
      spec.gaits.size());
  for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        auto& [point, samples] = by_gait.at(r.gait_index)[r.candidate];
        if (samples.empty()) {
          point.candidate = r.candidate;
          for (const Dimension& d : spec.dimensions)
            point.point.emplace_back(d.name, r.point_value(d.name).value_or(0.0));
        }
        samples.push_back({replicate_fell(r), r.result.v_forward, r.result.cot});
      },
      nullptr, record_filter(spec));
  std::vector<std::vector<AtlasPoint>> out(spec.gaits.size());
  for (std::size_t g = 0; g < by_gait.size(); ++g)
    for (auto& [id, entry] : by_gait[g]) {
      entry.first.screen = engine::estimate_of(entry.second);
      out[g].push_back(std::move(entry.first));
    }
  return out;
}

// The scenarios of `runs` replicates of a screened point from replicate `first` on (paired across points).
std::vector<engine::Scenario> point_scenarios(const SearchSpec& spec, std::size_t gait, const AtlasPoint& p,
                                              std::uint64_t first, int runs) {
  Candidate c;
  c.gait_index = gait;
  c.point_id = p.candidate;
  for (const auto& [name, value] : p.point) c.values.push_back(value);
  const engine::Scenario base = base_scenario(spec, gait);
  std::vector<engine::Scenario> out;
  for (int k = 0; k < runs; ++k) {
    c.replicate = first + static_cast<std::uint64_t>(k);
    out.push_back(scenario_for(spec, base, c));
  }
  return out;
}

// Replicate `replicate` of a scenario that is no point of the space (a preset, a ramp): its CPG start and,
// with the space's "vary", the world the points' replicate of that index draws.
engine::Scenario replicate_of(const SearchSpec& spec, const engine::Scenario& s, std::size_t gait,
                              std::uint64_t replicate) {
  Candidate c;
  c.gait_index = gait;
  c.incumbent = true;  // no dimension set
  c.replicate = replicate;
  c.values.assign(spec.dimensions.size(), 0.0);
  return scenario_for(spec, s, c);
}

// Runs the jobs not in `done` in batches, each logged as it finishes; returns every job's samples (resumed
// or run), or empty when *stop was set before all ran.
class JobRunner {
 public:
  JobRunner(const sim::A1Model& model, engine::Scheduler& scheduler, engine::ResultsLog& log,
            std::map<std::string, AtlasLine>& done, AtlasOutcome& outcome, const std::atomic<bool>* stop)
      : model_(model), scheduler_(scheduler), log_(log), done_(done), outcome_(outcome), stop_(stop) {}

  std::optional<std::vector<std::vector<AtlasSample>>> run(const std::vector<Job>& jobs) {
    std::vector<std::optional<std::vector<AtlasSample>>> got(jobs.size());
    std::vector<std::size_t> to_run;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const auto it = done_.find(key(jobs[i]));
      const std::size_t expected = jobs[i].segments ? jobs[i].segments : jobs[i].scenarios.size();
      if (it != done_.end() && it->second.samples.size() == expected) {
        got[i] = it->second.samples;
        ++outcome_.lines_resumed;
      } else {
        to_run.push_back(i);
      }
    }
    const std::size_t batch_runs = static_cast<std::size_t>(std::max(1, 16 * scheduler_.threads()));
    for (std::size_t from = 0; from < to_run.size();) {
      if (stop_ && stop_->load()) return std::nullopt;
      std::vector<engine::Scenario> scenarios;
      std::size_t to = from;
      while (to < to_run.size() && (to == from || scenarios.size() < batch_runs)) {
        const std::vector<engine::Scenario>& s = jobs[to_run[to]].scenarios;
        scenarios.insert(scenarios.end(), s.begin(), s.end());
        ++to;
      }
      const std::vector<engine::RunResult> runs = scheduler_.run_batch(model_, scenarios);
      outcome_.runs_simulated += static_cast<long>(runs.size());
      std::vector<std::string> lines;
      std::size_t r = 0;
      for (std::size_t k = from; k < to; ++k) {
        const Job& job = jobs[to_run[k]];
        AtlasLine line{job.stage, job.gait, job.candidate, {}};
        if (job.segments)
          line.samples = segment_samples(runs[r++], job.segments - 1);
        else
          for (std::size_t n = 0; n < job.scenarios.size(); ++n) line.samples.push_back(sample_of(runs[r++]));
        lines.push_back(to_json(line).dump());
        got[to_run[k]] = line.samples;
        done_.insert_or_assign(key(job), std::move(line));
      }
      log_.append(lines);
      from = to;
    }
    std::vector<std::vector<AtlasSample>> out;
    for (auto& g : got) out.push_back(std::move(*g));
    return out;
  }

 private:
  static std::string key(const Job& j) { return line_key(j.stage, j.gait, j.candidate); }

  const sim::A1Model& model_;
  engine::Scheduler& scheduler_;
  engine::ResultsLog& log_;
  std::map<std::string, AtlasLine>& done_;
  AtlasOutcome& outcome_;
  const std::atomic<bool>* stop_;
};

// A schedule of the speed ramp: its name ("atlas" or a gait) and the scenario that runs it.
struct AtlasRampSchedule {
  std::string name;
  engine::Scenario scenario;
};

// The atlas's schedule and each gait's own that can run (a gait without a cell that holds has none; a
// schedule that mixes trackers cannot run, and is named in `skipped` with why).
std::vector<AtlasRampSchedule> ramp_schedules(const AtlasSpec& spec, const engine::Atlas& atlas,
                                              std::vector<std::string>& skipped) {
  const AtlasSettings& a = spec.settings;
  const double duration =
      a.ramp_seconds_per_band * (atlas.bands.back().v_hi - atlas.bands.front().v_lo) / a.band_width;
  std::vector<AtlasRampSchedule> out;
  std::vector<std::string> names = {"atlas"};
  for (const std::string& g : spec.screen.gaits)
    if (std::any_of(atlas.cells.begin(), atlas.cells.end(), [&](const AtlasCell& c) {
          return c.gait == g && c.verdict == AtlasCell::Verdict::holds;
        }))
      names.push_back(g);
  for (const std::string& name : names) {
    engine::Scenario s = base_scenario(spec.screen, 0);
    s.duration = duration;
    try {
      s.schedule = engine::schedule_from_json(atlas_schedule(atlas, name == "atlas" ? "" : name, duration),
                                              s.params, "the ramp's schedule");
      gaits::validate(s.schedule);
    } catch (const std::invalid_argument& e) {
      skipped.push_back(name + ": " + e.what());
      continue;
    }
    s.params = s.schedule.segments[0].params;
    out.push_back({name, s});
  }
  return out;
}

// A ramp's segments over its runs.
engine::AtlasRamp ramp_of(const AtlasRampSchedule& r, const std::vector<std::vector<AtlasSample>>& runs) {
  engine::AtlasRamp ramp;
  ramp.schedule = r.name;
  const std::vector<gaits::ScheduleSegment>& segs = r.scenario.schedule.segments;
  std::vector<AtlasSample> whole;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    engine::AtlasRampSegment g;
    g.label = segs[k].label;
    g.t_start = segs[k].t_start;
    g.t_end = k + 1 < segs.size() ? segs[k + 1].t_start : r.scenario.duration;
    g.v_command = segs[k].v_command.value_or(0.0);
    std::vector<AtlasSample> in;
    for (const std::vector<AtlasSample>& run : runs) {
      in.push_back(run[k]);
      g.switch_falls += run[k].fell_in_switch ? 1 : 0;
    }
    g.estimate = engine::estimate_of(in);
    ramp.segments.push_back(std::move(g));
  }
  for (const std::vector<AtlasSample>& run : runs) whole.push_back(run.back());
  ramp.whole = engine::estimate_of(whole);
  return ramp;
}

std::size_t gait_index(const SearchSpec& spec, const std::string& gait) {
  return static_cast<std::size_t>(std::find(spec.gaits.begin(), spec.gaits.end(), gait) - spec.gaits.begin());
}

}  // namespace

SearchSpec front_stage_spec(const AtlasSpec& spec) {
  const engine::AtlasSettings& a = spec.settings;
  json j = to_json(spec.screen);
  j["description"] =
      "the gait atlas's front stage: NSGA-II on forward speed against cost of transport over the "
      "screen's space";
  j["sampler"] = "nsga2";
  j.erase("trials");
  j["nsga2"] = {{"generations", a.front_generations}, {"popsize", a.front_popsize}};
  j["replicates"] = a.front_replicates;
  j["objectives"] = {{{"metric", "v_forward"}, {"goal", "max"}}, {{"metric", "cot"}, {"goal", "min"}}};
  j["constraints"] = {{{"metric", "fall_rate"}, {"max", a.max_fall_rate}}};
  j["front"] = false;
  return parse_search_spec(j, "atlas front stage");
}

namespace {

// One search folder of the atlas (the screen or the front stage) run, its counts added to the outcome;
// false when a stop interrupted it.
bool run_stage_search(const sim::A1Model& model, const SearchSpec& spec, const SweepOptions& sweep,
                      AtlasOutcome& outcome) {
  const SweepOutcome o = run_sweep(model, spec, sweep);
  outcome.runs_simulated += static_cast<long>(o.progress.ran);
  outcome.screen_resumed += o.progress.resumed;
  outcome.rejected.insert(outcome.rejected.end(), o.rejected.begin(), o.rejected.end());
  outcome.interrupted = o.interrupted;
  return !o.interrupted;
}

// The stages after the screens: each builds its jobs, runs them through the folder's runner and reads
// what they measured into the cells; false when a stop interrupted it.
struct AtlasStages {
  const AtlasSpec& spec;
  JobRunner& runner;
  AtlasOutcome& outcome;

  std::optional<std::vector<std::vector<AtlasSample>>> run(const std::vector<Job>& jobs) {
    auto got = runner.run(jobs);
    if (!got) outcome.interrupted = true;
    return got;
  }

  // Each band's cheapest point moved to its neighbouring bands by its frequencies, on the screen's
  // replicates; what it finds joins the screened points.
  bool transfer(std::vector<std::vector<AtlasPoint>>& points) {
    const SearchSpec& screen = spec.screen;
    std::vector<Job> jobs;
    std::vector<std::vector<AtlasPoint>> moved(screen.gaits.size());
    for (std::size_t g = 0; g < screen.gaits.size(); ++g) {
      moved[g] = transferred_points(screen, points[g], spec.settings);
      for (const AtlasPoint& p : moved[g])
        jobs.push_back({"transfer", screen.gaits[g], p.candidate,
                        point_scenarios(screen, g, p, 0, static_cast<int>(screen.replicates))});
    }
    const auto got = run(jobs);
    if (!got) return false;
    std::size_t j = 0;
    for (std::size_t g = 0; g < moved.size(); ++g)
      for (AtlasPoint& p : moved[g]) {
        p.screen = engine::estimate_of((*got)[j++]);
        points[g].push_back(std::move(p));
      }
    return true;
  }

  // Every contender on fresh paired replicates; each cell chooses.
  bool fresh(std::vector<AtlasCell>& cells) {
    std::vector<Job> jobs;
    for (const AtlasCell& c : cells)
      for (const AtlasPoint& p : c.contenders)
        jobs.push_back({"fresh", c.gait, p.candidate,
                        point_scenarios(spec.screen, gait_index(spec.screen, c.gait), p,
                                        engine::kFreshReplicates, spec.settings.fresh)});
    const auto got = run(jobs);
    if (!got) return false;
    std::size_t j = 0;
    for (AtlasCell& c : cells) {
      for (AtlasPoint& p : c.contenders) p.fresh = engine::estimate_of((*got)[j++]);
      choose(c, spec.settings);
    }
    return true;
  }

  // A chosen point's runs on the hold-out replicates (or, with `backend`, the same in another engine).
  Job chosen_job(const std::string& stage, const AtlasCell& c, std::optional<sim::Backend> backend) const {
    const AtlasPoint& p = c.contenders[*c.chosen];
    Job job{stage, c.gait, p.candidate,
            point_scenarios(spec.screen, gait_index(spec.screen, c.gait), p, engine::kHoldoutReplicates,
                            spec.settings.holdout)};
    if (backend)
      for (engine::Scenario& s : job.scenarios) s.backend = *backend;
    return job;
  }

  // The chosen points' hold-out, and the presets on the same replicates.
  bool holdout(std::vector<AtlasCell>& cells) {
    std::vector<Job> jobs;
    for (const AtlasCell& c : cells)
      if (c.chosen) jobs.push_back(chosen_job("holdout", c, std::nullopt));
    for (std::size_t g = 0; g < spec.screen.gaits.size(); ++g) {
      Job preset{"preset", spec.screen.gaits[g], 0, {}};
      const engine::Scenario base = base_scenario(spec.screen, g);
      for (int k = 0; k < spec.settings.holdout; ++k)
        preset.scenarios.push_back(
            replicate_of(spec.screen, base, g, engine::kHoldoutReplicates + static_cast<std::uint64_t>(k)));
      jobs.push_back(std::move(preset));
    }
    const auto got = run(jobs);
    if (!got) return false;
    std::size_t j = 0;
    for (AtlasCell& c : cells)
      if (c.chosen) judge_claim(c, engine::estimate_of((*got)[j++]), spec.settings);
    for (const std::string& gait : spec.screen.gaits)
      outcome.atlas.presets.push_back({gait, engine::estimate_of((*got)[j++])});
    return true;
  }

  // Every cell that holds re-scored in the other engine, on the same hold-out replicates.
  bool check(std::vector<AtlasCell>& cells) {
    if (spec.settings.check_backend.empty()) return true;
    const sim::Backend other =
        engine::parse_enum<sim::Backend>("--check-backend", spec.settings.check_backend);
    std::vector<Job> jobs;
    for (const AtlasCell& c : cells)
      if (c.verdict == AtlasCell::Verdict::holds) jobs.push_back(chosen_job("check", c, other));
    const auto got = run(jobs);
    if (!got) return false;
    std::size_t j = 0;
    for (AtlasCell& c : cells)
      if (c.verdict == AtlasCell::Verdict::holds)
        judge_check(c, engine::estimate_of((*got)[j++]), spec.settings);
    return true;
  }

  // The speed ramp: the atlas's schedule and each gait's own, on the same replicates.
  bool ramps() {
    const AtlasSettings& settings = spec.settings;
    if (settings.ramp_replicates <= 0 || outcome.atlas.bands.empty()) return true;
    const std::vector<AtlasRampSchedule> schedules =
        ramp_schedules(spec, outcome.atlas, outcome.skipped_ramps);
    std::vector<Job> jobs;
    for (const AtlasRampSchedule& r : schedules)
      for (int k = 0; k < settings.ramp_replicates; ++k) {
        const engine::Scenario s =
            replicate_of(spec.screen, r.scenario, 0, kRampReplicates + static_cast<std::uint64_t>(k));
        jobs.push_back({"ramp", r.name, static_cast<std::uint64_t>(k), {s}, s.schedule.segments.size() + 1});
      }
    const auto got = run(jobs);
    if (!got) return false;
    std::size_t j = 0;
    for (const AtlasRampSchedule& r : schedules) {
      std::vector<std::vector<AtlasSample>> runs;
      for (int k = 0; k < settings.ramp_replicates; ++k) runs.push_back((*got)[j++]);
      outcome.atlas.ramps.push_back(ramp_of(r, runs));
    }
    return true;
  }
};

// The screen and the front stage, each a search folder of its own and resumable as every search is; their
// points per gait (the front stage's under kFrontIds), or nothing when a stop interrupted them.
std::optional<std::vector<std::vector<AtlasPoint>>> screen_points(const AtlasSpec& spec,
                                                                  const sim::A1Model& model,
                                                                  const SweepOptions& sweep,
                                                                  AtlasOutcome& outcome) {
  if (!run_stage_search(model, spec.screen, sweep, outcome)) return std::nullopt;
  // (Lines of the log the screen did not count were named by the sweep; they are not counted here either.)
  std::vector<std::vector<AtlasPoint>> points = screened_points(spec.screen, sweep.out_dir / "results.jsonl");
  // The front stage: NSGA-II on speed against cost; a fixed design rarely reaches the corner of high
  // frequencies where the fast cheap points lie.
  if (spec.settings.front_popsize <= 0) return points;
  const SearchSpec front = front_stage_spec(spec);
  SweepOptions f = sweep;
  f.out_dir = sweep.out_dir.parent_path() / "front";
  if (!run_stage_search(model, front, f, outcome)) return std::nullopt;
  std::vector<std::vector<AtlasPoint>> found = screened_points(front, f.out_dir / "results.jsonl");
  for (std::size_t g = 0; g < found.size(); ++g)
    for (AtlasPoint& p : found[g]) {
      p.candidate += kFrontIds;
      points[g].push_back(std::move(p));
    }
  return points;
}

}  // namespace

AtlasOutcome run_atlas(const AtlasSpec& spec, const sim::A1Model& model, int threads,
                       const std::filesystem::path& dir, const std::atomic<bool>* stop) {
  validate(spec);
  engine::require_output_folder(dir, "--out");
  std::filesystem::create_directories(dir);
  engine::refuse_foreign_files(dir, {".gaitsweep.lock", "atlas-spec.json", "cells.jsonl"});
  engine::refuse_other_kind(dir, engine::FolderKind::atlas, "atlas");
  const engine::FolderLock lock(dir);
  engine::claim_settings_file(dir / "atlas-spec.json", to_json(spec), "atlas");

  AtlasOutcome outcome;
  outcome.atlas.settings = spec.settings;
  // 1. The screens.
  SweepOptions sweep;
  sweep.out_dir = dir / "screen";
  sweep.threads = threads;
  sweep.stop = stop;
  std::optional<std::vector<std::vector<AtlasPoint>>> points = screen_points(spec, model, sweep, outcome);
  if (!points) return outcome;

  // 2. What an earlier invocation finished of the cells' stages.
  const std::filesystem::path cells_file = dir / "cells.jsonl";
  std::map<std::string, AtlasLine> done;
  if (std::filesystem::exists(cells_file)) {
    ResumedAtlasLines resumed =
        resumed_atlas_lines(engine::read_file(cells_file, "cells.jsonl"), spec, cells_file.string());
    done = std::move(resumed.done);
    outcome.rejected.insert(outcome.rejected.end(), resumed.rejected.begin(), resumed.rejected.end());
  }
  engine::ResultsLog log(cells_file);
  engine::Scheduler scheduler(threads);
  JobRunner runner(model, scheduler, log, done, outcome, stop);
  AtlasStages stages{spec, runner, outcome};

  if (!stages.transfer(*points)) return outcome;
  std::vector<AtlasCell>& cells = outcome.atlas.cells;
  for (std::size_t g = 0; g < spec.screen.gaits.size(); ++g) {
    std::vector<AtlasCell> gait_cells = screen_cells(spec.screen.gaits[g], (*points)[g], spec.settings);
    cells.insert(cells.end(), gait_cells.begin(), gait_cells.end());
  }
  if (!stages.fresh(cells) || !stages.holdout(cells) || !stages.check(cells)) return outcome;
  // Across gaits, then the ramp.
  outcome.atlas.bands = compare_bands(cells, spec.settings);
  outcome.atlas.switches = gait_switches(outcome.atlas.bands, cells, spec.settings);
  stages.ramps();
  return outcome;
}

}  // namespace gaitsweep::search
