#include "engine/records/atlas_cell.hpp"

#include <cmath>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {

using nlohmann::json;

AtlasEstimate estimate_of(const std::vector<AtlasSample>& samples) {
  AtlasEstimate e;
  double v_sum = 0, v_sq = 0, c_sum = 0, c_sq = 0;
  for (const AtlasSample& s : samples) {
    ++e.runs;
    if (s.fell) {
      ++e.falls;
      continue;
    }
    if (!s.cot) continue;
    ++e.measured;
    v_sum += s.v_forward;
    v_sq += s.v_forward * s.v_forward;
    c_sum += *s.cot;
    c_sq += *s.cot * *s.cot;
  }
  if (e.measured == 0) return e;
  const double n = e.measured;
  e.v_mean = v_sum / n;
  e.cot_mean = c_sum / n;
  if (e.measured > 1) {
    // Sample variances from the sums (the runs of one point spread far less than their means' size).
    const double v_var = std::max(0.0, (v_sq - n * e.v_mean * e.v_mean) / (n - 1));
    const double c_var = std::max(0.0, (c_sq - n * e.cot_mean * e.cot_mean) / (n - 1));
    e.v_std_error = std::sqrt(v_var / n);
    e.cot_std_error = std::sqrt(c_var / n);
  }
  return e;
}

std::string verdict_name(AtlasCell::Verdict v) {
  switch (v) {
    case AtlasCell::Verdict::holds:
      return "holds";
    case AtlasCell::Verdict::none_held:
      return "no contender held on fresh replicates";
    case AtlasCell::Verdict::claim_fell:
      return "the hold-out fell too often";
    case AtlasCell::Verdict::claim_off_band:
      return "the hold-out's speed left the band";
  }
  return "";
}

json to_json(const AtlasEstimate& e) {
  return {{"runs", e.runs},
          {"falls", e.falls},
          {"measured", e.measured},
          {"v_mean", e.v_mean},
          {"v_std_error", e.v_std_error},
          {"cot_mean", e.cot_mean},
          {"cot_std_error", e.cot_std_error}};
}

json to_json(const AtlasSettings& s) {
  return {{"band_width", s.band_width},
          {"contenders", s.contenders},
          {"fresh", s.fresh},
          {"holdout", s.holdout},
          {"max_fall_rate", s.max_fall_rate},
          {"confidence", s.confidence},
          {"check_backend", s.check_backend.empty() ? json() : json(s.check_backend)},
          {"transfer", s.transfer},
          {"ramp_replicates", s.ramp_replicates},
          {"ramp_seconds_per_band", s.ramp_seconds_per_band},
          {"front_popsize", s.front_popsize},
          {"front_generations", s.front_generations},
          {"front_replicates", s.front_replicates}};
}

namespace {

json point_to_json(const AtlasPoint& p) {
  json coordinates = json::object();
  for (const auto& [name, value] : p.point) coordinates[name] = value;
  json j = {{"candidate", p.candidate}, {"point", coordinates}, {"screen", to_json(p.screen)}};
  j["fresh"] = p.fresh ? to_json(*p.fresh) : json();
  j["from"] = p.from ? json(*p.from) : json();
  return j;
}

json optional_number(const std::optional<double>& v) {
  return v ? json(*v) : json();
}

}  // namespace

json to_json(const Atlas& a) {
  json cells = json::array();
  for (const AtlasCell& c : a.cells) {
    json contenders = json::array();
    for (const AtlasPoint& p : c.contenders) contenders.push_back(point_to_json(p));
    cells.push_back({{"gait", c.gait},
                     {"band", c.band},
                     {"v_lo", c.v_lo},
                     {"v_hi", c.v_hi},
                     {"verdict", verdict_name(c.verdict)},
                     {"holds", c.verdict == AtlasCell::Verdict::holds},
                     {"chosen", c.chosen ? json(c.contenders[*c.chosen].candidate) : json()},
                     {"claim", c.claim ? to_json(*c.claim) : json()},
                     {"check", c.check ? to_json(*c.check) : json()},
                     {"engines_agree", c.engines_agree ? json(*c.engines_agree) : json()},
                     {"contenders", contenders}});
  }
  json presets = json::array();
  for (const AtlasPreset& p : a.presets)
    presets.push_back({{"gait", p.gait}, {"estimate", to_json(p.estimate)}});
  json bands = json::array();
  for (const AtlasBand& b : a.bands)
    bands.push_back({{"band", b.band},
                     {"v_lo", b.v_lo},
                     {"v_hi", b.v_hi},
                     {"gaits", b.gaits},
                     {"difference", optional_number(b.difference)},
                     {"difference_std_error", optional_number(b.difference_std_error)},
                     {"separated", b.separated},
                     {"engines_agree", b.engines_agree ? json(*b.engines_agree) : json()},
                     {"check_cheapest", b.check_cheapest ? json(*b.check_cheapest) : json()}});
  json switches = json::array();
  for (const AtlasSwitch& s : a.switches)
    switches.push_back({{"from", s.from_gait},
                        {"to", s.to_gait},
                        {"v_below", s.v_below},
                        {"v_above", s.v_above},
                        {"v_cross", optional_number(s.v_cross)},
                        {"separated", s.separated},
                        {"engines_agree", s.engines_agree ? json(*s.engines_agree) : json()},
                        {"decided", s.decided}});
  json ramps = json::array();
  for (const AtlasRamp& r : a.ramps) {
    json segments = json::array();
    for (const AtlasRampSegment& g : r.segments)
      segments.push_back({{"label", g.label},
                          {"t_start", g.t_start},
                          {"t_end", g.t_end},
                          {"v_command", g.v_command},
                          {"estimate", to_json(g.estimate)},
                          {"switch_falls", g.switch_falls}});
    ramps.push_back({{"schedule", r.schedule}, {"segments", segments}, {"whole", to_json(r.whole)}});
  }
  return {{"settings", to_json(a.settings)},
          {"cells", cells},
          {"presets", presets},
          {"bands", bands},
          {"switches", switches},
          {"ramps", ramps}};
}

}  // namespace gaitsweep::engine

namespace gaitsweep::engine {
namespace {

// Typed fields of one object of atlas.json, each error naming where, the key and its value.
struct Reader {
  const json& j;
  std::string at;

  const json& need(const char* key) const {
    if (!j.is_object()) throw ConfigError(at + " is not a JSON object");
    if (!j.contains(key)) throw ConfigError(at + "." + key + " is missing");
    return j[key];
  }
  [[noreturn]] void bad(const char* key, const char* expected) const {
    throw ConfigError(at + "." + key + " = " + j[key].dump() + " is not " + expected);
  }
  double number(const char* key) const {
    const json& v = need(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) bad(key, "a finite number");
    return v.get<double>();
  }
  std::optional<double> optional_number(const char* key) const {
    return need(key).is_null() ? std::nullopt : std::optional(number(key));
  }
  int count(const char* key) const {
    const json& v = need(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > (1 << 30))
      bad(key, "a whole number >= 0");
    return static_cast<int>(v.get<std::int64_t>());
  }
  std::uint64_t id(const char* key) const {
    const json& v = need(key);
    if (!v.is_number_unsigned()) bad(key, "a whole number >= 0");
    return v.get<std::uint64_t>();
  }
  bool flag(const char* key) const {
    if (!need(key).is_boolean()) bad(key, "true or false");
    return j[key].get<bool>();
  }
  std::optional<bool> optional_flag(const char* key) const {
    return need(key).is_null() ? std::nullopt : std::optional(flag(key));
  }
  std::string text(const char* key) const {
    if (!need(key).is_string()) bad(key, "a string");
    return j[key].get<std::string>();
  }
  const json& array(const char* key) const {
    if (!need(key).is_array()) bad(key, "an array");
    return j[key];
  }
  Reader at_index(const char* key, std::size_t i) const {
    return {j[key][i], at + "." + key + "[" + std::to_string(i) + "]"};
  }
};

std::optional<AtlasEstimate> estimate_from(const Reader& parent, const char* key) {
  if (parent.need(key).is_null()) return std::nullopt;
  const Reader r{parent.j[key], parent.at + "." + key};
  AtlasEstimate e;
  e.runs = r.count("runs");
  e.falls = r.count("falls");
  e.measured = r.count("measured");
  e.v_mean = r.number("v_mean");
  e.v_std_error = r.number("v_std_error");
  e.cot_mean = r.number("cot_mean");
  e.cot_std_error = r.number("cot_std_error");
  if (e.falls > e.runs || e.measured > e.runs - e.falls)
    throw ConfigError(r.at + ": falls and measured must fit in runs");
  return e;
}

AtlasCell::Verdict verdict_from(const Reader& r) {
  const std::string name = r.text("verdict");
  for (AtlasCell::Verdict v : {AtlasCell::Verdict::holds, AtlasCell::Verdict::none_held,
                               AtlasCell::Verdict::claim_fell, AtlasCell::Verdict::claim_off_band})
    if (verdict_name(v) == name) return v;
  r.bad("verdict", "a verdict of an atlas cell");
}

AtlasCell cell_from(const Reader& r) {
  AtlasCell c;
  c.gait = r.text("gait");
  c.band = r.count("band");
  c.v_lo = r.number("v_lo");
  c.v_hi = r.number("v_hi");
  c.verdict = verdict_from(r);
  for (std::size_t i = 0; i < r.array("contenders").size(); ++i) {
    const Reader p = r.at_index("contenders", i);
    AtlasPoint point;
    point.candidate = p.id("candidate");
    if (!p.need("point").is_object()) p.bad("point", "an object of coordinates");
    for (const auto& [name, value] : p.j["point"].items()) {
      if (!value.is_number()) throw ConfigError(p.at + ".point." + name + " is not a number");
      point.point.emplace_back(name, value.get<double>());
    }
    point.screen = *estimate_from(p, "screen");
    point.fresh = estimate_from(p, "fresh");
    if (!p.need("from").is_null()) point.from = p.id("from");
    c.contenders.push_back(std::move(point));
  }
  if (!r.need("chosen").is_null()) {
    const std::uint64_t chosen = r.id("chosen");
    for (std::size_t i = 0; i < c.contenders.size(); ++i)
      if (c.contenders[i].candidate == chosen) c.chosen = i;
    if (!c.chosen)
      throw ConfigError(r.at + ".chosen = " + std::to_string(chosen) + " is none of its contenders");
  }
  c.claim = estimate_from(r, "claim");
  c.check = estimate_from(r, "check");
  c.engines_agree = r.optional_flag("engines_agree");
  if (c.verdict == AtlasCell::Verdict::holds && (!c.chosen || !c.claim))
    throw ConfigError(r.at + ": a cell that holds needs its chosen point and claim");
  return c;
}

}  // namespace

Atlas atlas_from_json(const json& j, std::string_view where) {
  const Reader r{j, std::string(where)};
  Atlas a;
  const Reader s{r.need("settings"), r.at + ".settings"};
  a.settings.band_width = s.number("band_width");
  a.settings.contenders = s.count("contenders");
  a.settings.fresh = s.count("fresh");
  a.settings.holdout = s.count("holdout");
  a.settings.max_fall_rate = s.number("max_fall_rate");
  a.settings.confidence = s.number("confidence");
  a.settings.transfer = s.count("transfer");
  a.settings.ramp_replicates = s.count("ramp_replicates");
  a.settings.ramp_seconds_per_band = s.number("ramp_seconds_per_band");
  a.settings.front_popsize = s.count("front_popsize");
  a.settings.front_generations = s.count("front_generations");
  a.settings.front_replicates = s.count("front_replicates");
  if (!s.need("check_backend").is_null()) a.settings.check_backend = s.text("check_backend");
  for (std::size_t i = 0; i < r.array("cells").size(); ++i)
    a.cells.push_back(cell_from(r.at_index("cells", i)));
  for (std::size_t i = 0; i < r.array("presets").size(); ++i) {
    const Reader p = r.at_index("presets", i);
    a.presets.push_back({p.text("gait"), *estimate_from(p, "estimate")});
  }
  for (std::size_t i = 0; i < r.array("bands").size(); ++i) {
    const Reader b = r.at_index("bands", i);
    AtlasBand band;
    band.band = b.count("band");
    band.v_lo = b.number("v_lo");
    band.v_hi = b.number("v_hi");
    for (const json& g : b.array("gaits")) {
      if (!g.is_string()) b.bad("gaits", "an array of gait names");
      band.gaits.push_back(g.get<std::string>());
    }
    if (band.gaits.empty()) b.bad("gaits", "a non-empty array of gait names");
    band.difference = b.optional_number("difference");
    band.difference_std_error = b.optional_number("difference_std_error");
    band.separated = b.flag("separated");
    band.engines_agree = b.optional_flag("engines_agree");
    if (!b.need("check_cheapest").is_null()) band.check_cheapest = b.text("check_cheapest");
    a.bands.push_back(std::move(band));
  }
  for (std::size_t i = 0; i < r.array("switches").size(); ++i) {
    const Reader w = r.at_index("switches", i);
    AtlasSwitch sw;
    sw.from_gait = w.text("from");
    sw.to_gait = w.text("to");
    sw.v_below = w.number("v_below");
    sw.v_above = w.number("v_above");
    sw.v_cross = w.optional_number("v_cross");
    sw.separated = w.flag("separated");
    sw.engines_agree = w.optional_flag("engines_agree");
    sw.decided = w.flag("decided");
    a.switches.push_back(std::move(sw));
  }
  for (std::size_t i = 0; i < r.array("ramps").size(); ++i) {
    const Reader m = r.at_index("ramps", i);
    AtlasRamp ramp;
    ramp.schedule = m.text("schedule");
    for (std::size_t k = 0; k < m.array("segments").size(); ++k) {
      const Reader g = m.at_index("segments", k);
      ramp.segments.push_back({g.text("label"), g.number("t_start"), g.number("t_end"), g.number("v_command"),
                               *estimate_from(g, "estimate"), g.count("switch_falls")});
    }
    ramp.whole = *estimate_from(m, "whole");
    a.ramps.push_back(std::move(ramp));
  }
  return a;
}

}  // namespace gaitsweep::engine
