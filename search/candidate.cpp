#include "search/candidate.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>

#include "engine/config_error.hpp"
#include "engine/records/validation.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/gait_params.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::search {

std::uint64_t point_start(const SearchSpec& spec, const Candidate& c) {
  std::uint64_t h = gaits::derive_seed(spec.seed ^ 0x7374617274ull, c.gait_index);
  for (double v : c.values) h = gaits::derive_seed(h, std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v));
  return 1 + h % kPointStarts;
}

engine::Scenario scenario_for(const SearchSpec& spec, const engine::Scenario& gait_base, const Candidate& c) {
  engine::Scenario s = gait_base;
  for (std::size_t i = 0; !c.incumbent && i < spec.dimensions.size(); ++i) {
    const Dimension& d = spec.dimensions[i];
    if (d.scenario_field) {
      const engine::ScenarioField& f = *engine::find_scenario_field(d.name);
      f.set(s, engine::checked_value(f, d.value_json(c.values[i]), "dimension " + d.name));
    } else {
      gaits::set_param(s.params, d.name, c.values[i]);
    }
  }
  s.replicate = c.replicate;
  if (spec.starts == StartKind::per_point && !c.incumbent && c.replicate < engine::kFreshReplicates)
    s.replicate = point_start(spec, c) + c.replicate;
  if (c.replicate > 0 && spec.vary.any()) {
    // The world's draws of replicate k: a seed of its own for the box field and payload offset, and
    // friction and payload mass drawn from the point's stream.
    const std::uint64_t stream = c.replicate >= engine::kFreshReplicates ? 0 : c.point_id;
    gaits::SplitMix64 rng(
        gaits::derive_seed(gaits::derive_seed(spec.seed ^ 0x7661727931ull, stream), c.replicate));
    if (spec.vary.terrain) s.seed = gaits::derive_seed(s.seed, 0x1000 + c.replicate);
    if (spec.vary.friction)
      s.ground_friction = rng.uniform(spec.vary.friction->first, spec.vary.friction->second);
    if (spec.vary.payload) s.payload_mass = rng.uniform(spec.vary.payload->first, spec.vary.payload->second);
  }
  if (c.rung) {
    s.duration = *c.rung;
    // Every rung restores its world at the earlier rungs' ends, so a survivor continues its run of the rung
    // before instead of simulating it again (engine/continuation_store.hpp); the last rung keeps no end.
    if (spec.halving) {
      const std::vector<double>& d = spec.halving->durations;
      for (std::size_t k = 0; k + 1 < d.size(); ++k)
        if (d[k] < s.duration + 0.5 * s.dt) s.checkpoints.push_back(d[k]);
      std::sort(s.checkpoints.begin(), s.checkpoints.end());
      s.checkpoints.erase(std::unique(s.checkpoints.begin(), s.checkpoints.end()), s.checkpoints.end());
    }
  }
  return s;
}

Candidate candidate_of_row(const SearchSpec& spec, const engine::CandidateRow& row) {
  Candidate c;
  c.gait_index = row.gait_index;
  c.point_id = row.candidate;
  for (const Dimension& d : spec.dimensions) {
    nlohmann::json v;
    for (const auto& [k, x] : row.point)
      if (k == d.name) v = x;
    if (!d.labels.empty()) {
      const auto it = std::find(d.labels.begin(), d.labels.end(), v);
      c.values.push_back(static_cast<double>(it - d.labels.begin()));
    } else {
      if (!v.is_number())
        throw engine::ConfigError("candidate " + std::to_string(row.candidate) + " lacks " + d.name);
      c.values.push_back(v.get<double>());
    }
  }
  return c;
}

std::vector<double> coordinates_of(const SearchSpec& spec, const engine::Scenario& s) {
  std::vector<double> out;
  for (const Dimension& d : spec.dimensions) {
    if (!d.scenario_field) {
      out.push_back(gaits::get_param(s.params, d.name));
      continue;
    }
    const nlohmann::json v = engine::find_scenario_field(d.name)->get(s);
    if (!d.labels.empty()) {
      const auto it = std::find(d.labels.begin(), d.labels.end(), v);
      out.push_back(it == d.labels.end() ? 0.0 : static_cast<double>(it - d.labels.begin()));
    } else {
      out.push_back(v.is_number() ? v.get<double>() : 0.0);
    }
  }
  return out;
}

nlohmann::json point_json(const SearchSpec& spec, const Candidate& c) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.dimensions.size(); ++i)
    j[spec.dimensions[i].name] = spec.dimensions[i].value_json(c.values[i]);
  return j;
}

namespace {

// 16 hex digits of the 64-bit FNV-1a hash of `text`.
std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string run_id(const engine::Scenario& scenario) {
  return fnv1a_hex(engine::to_json(scenario).dump());
}

std::string incumbent_run_id(const engine::Scenario& scenario) {
  return fnv1a_hex("incumbent " + engine::to_json(scenario).dump());
}

}  // namespace gaitsweep::search
