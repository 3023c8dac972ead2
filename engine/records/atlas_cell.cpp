#include "engine/records/atlas_cell.hpp"

#include <cmath>

#include <boost/math/distributions/normal.hpp>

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

double normal_quantile(double confidence) {
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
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
          {"check_backend", s.check_backend.empty() ? json() : json(s.check_backend)}};
}

namespace {

json point_to_json(const AtlasPoint& p) {
  json coordinates = json::object();
  for (const auto& [name, value] : p.point) coordinates[name] = value;
  json j = {{"candidate", p.candidate}, {"point", coordinates}, {"screen", to_json(p.screen)}};
  j["fresh"] = p.fresh ? to_json(*p.fresh) : json();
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
                        {"decided", s.decided}});
  return {{"settings", to_json(a.settings)},
          {"cells", cells},
          {"presets", presets},
          {"bands", bands},
          {"switches", switches}};
}

}  // namespace gaitsweep::engine
