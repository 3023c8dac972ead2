#include "engine/records/run_record.hpp"

#include <algorithm>
#include <cmath>

#include "engine/config_error.hpp"
#include "engine/records/validation.hpp"
#include "engine/run_result_json.hpp"

namespace gaitsweep::engine {

std::optional<double> RunRecord::point_value(std::string_view name) const {
  for (const auto& [k, v] : point)
    if (k == name) return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
  return std::nullopt;
}

nlohmann::json to_json(const RunRecord& r) {
  nlohmann::json j = to_json(r.result);
  j["run_id"] = r.run_id;
  j["index"] = r.index;
  j["gait"] = r.gait;
  j["gait_index"] = r.gait_index;
  nlohmann::json point = nlohmann::json::object();
  for (const auto& [k, v] : r.point) point[k] = v;
  j["point"] = point;
  j["seed"] = r.seed;
  if (r.candidate != r.index) j["candidate"] = r.candidate;
  if (r.replicate != 0) j["replicate"] = r.replicate;
  if (r.rung) j["rung"] = *r.rung;
  return j;
}

RunRecord run_record_from_json(const nlohmann::json& j, std::string_view where) {
  const std::string at(where);
  if (!j.is_object()) throw ConfigError(at + ": a run record must be a JSON object");
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw ConfigError(at + ": " + key + " is missing");
    return j[key];
  };
  RunRecord r;
  const nlohmann::json& id = need("run_id");
  if (!id.is_string() || id.get<std::string>().size() != 16)
    throw ConfigError(at + ": run_id = " + id.dump() + " is not 16 hex digits");
  r.run_id = id.get<std::string>();
  for (const char* key : {"index", "gait_index", "seed"})
    if (!need(key).is_number_unsigned())
      throw ConfigError(at + ": " + key + " = " + j[key].dump() + " is not a non-negative whole number");
  r.index = j["index"].get<std::uint64_t>();
  r.gait_index = j["gait_index"].get<std::size_t>();
  r.seed = j["seed"].get<std::uint64_t>();
  if (!need("gait").is_string()) throw ConfigError(at + ": gait = " + j["gait"].dump() + " is not a name");
  r.gait = j["gait"].get<std::string>();
  const nlohmann::json& point = need("point");
  if (!point.is_object()) throw ConfigError(at + ": point is not an object");
  for (const auto& [k, v] : point.items()) r.point.emplace_back(k, v);
  r.candidate = r.index;
  for (const char* key : {"candidate", "replicate"})
    if (j.contains(key) && !j[key].is_number_unsigned())
      throw ConfigError(at + ": " + key + " = " + j[key].dump() + " is not a non-negative whole number");
  if (j.contains("candidate")) r.candidate = j["candidate"].get<std::uint64_t>();
  if (j.contains("replicate")) r.replicate = j["replicate"].get<std::uint64_t>();
  if (j.contains("rung")) {
    if (!j["rung"].is_number()) throw ConfigError(at + ": rung = " + j["rung"].dump() + " is not a duration");
    r.rung = j["rung"].get<double>();
  }
  r.result = run_result_from_json(j, where);
  return r;
}

std::optional<double> ranking_objective(const RunRecord& r) {
  if (r.result.status == RunStatus::failed || !std::isfinite(r.result.objective)) return std::nullopt;
  return r.result.objective;
}

bool ranks_above(const RunRecord& a, const RunRecord& b) {
  const std::optional<double> x = ranking_objective(a), y = ranking_objective(b);
  if (x && y && *x != *y) return *x > *y;
  if (x.has_value() != y.has_value()) return x.has_value();
  return a.index < b.index;
}

double replicate_objective(const RunRecord& r) {
  return ranking_objective(r).value_or(0.0);
}

bool replicate_fell(const RunRecord& r) {
  return r.result.status != RunStatus::finished || r.result.fallen_eq18;
}

bool replicate_ended_by_fall(const RunRecord& r) {
  return r.result.status == RunStatus::failed || r.result.fallen_eq18;
}

void BestPerGait::offer(const RunRecord& r) {
  if (r.gait_index >= best_.size() || !ranking_objective(r) || is_validation_run(r)) return;
  std::optional<RunRecord>& b = best_[r.gait_index];
  if (!b || ranks_above(r, *b)) b = r;
}

}  // namespace gaitsweep::engine
