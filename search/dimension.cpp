#include "search/dimension.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include "engine/config_error.hpp"
#include "engine/params_json.hpp"
#include "engine/scenario_fields.hpp"
#include "gaits/gait_params.hpp"

namespace gaitsweep::search {
namespace {
using engine::ConfigError;

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
// Each value once: a repeated value would run its points twice, and which copy counts as the best would
// depend on the batch size.
template <class T>
void require_distinct(const std::vector<T>& values, const std::string& what) {
  std::vector<std::size_t> order(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (values[order[k]] == values[order[k - 1]])
      throw ConfigError(what + "[" + std::to_string(order[k]) +
                        "] = " + nlohmann::json(values[order[k]]).dump() + " repeats " + what + "[" +
                        std::to_string(order[k - 1]) + "]; each value may appear once");
}

void check_keys(const nlohmann::json& j, std::initializer_list<const char*> accepted) {
  for (const auto& [key, v] : j.items()) {
    bool ok = false;
    std::string list;
    for (const char* a : accepted) {
      ok = ok || key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw ConfigError("key '" + key + "' is unknown; accepted: " + list);
  }
}

// A scenario field as an axis: names and flags by "values"; numbers like gait parameters, in the field's
// range; whole-number fields (iterations, seed) with whole values only.
Dimension parse_field_dimension(const nlohmann::json& j, const engine::ScenarioField& f, Dimension d) {
  using engine::FieldKind;
  d.scenario_field = true;
  const std::string where = "dimension " + d.name;
  if (f.kind == FieldKind::choice || f.kind == FieldKind::flag) {
    check_keys(j, {"name", "values"});
    if (!j.contains("values") || !j["values"].is_array() || j["values"].empty())
      throw ConfigError("\"values\" must be a non-empty array; accepted: " + gaits::accepted_values(f));
    for (const nlohmann::json& v : j["values"]) {
      d.labels.push_back(engine::checked_value(f, v, where));
      d.values.push_back(static_cast<double>(d.values.size()));
    }
    require_distinct(d.labels, "values");
    return d;
  }
  check_keys(j, {"name", "values", "min", "max", "step"});
  const bool whole = f.kind == FieldKind::whole || f.kind == FieldKind::count;
  const double lo = f.kind == FieldKind::count ? 0 : f.min;
  const double hi = f.kind == FieldKind::count ? 9.007199254740992e15 : f.max;
  auto accept = [&](const nlohmann::json& v, const std::string& key) {
    const double x = engine::json_number(v, key);
    if (!(x >= lo && x <= hi) || (whole && x != std::floor(x)))
      throw ConfigError(key + " = " + v.dump() + " is invalid; accepted: " +
                        (f.kind == FieldKind::count ? std::string("whole numbers from 0 to 2^53")
                                                    : gaits::accepted_values(f)));
    return x;
  };
  if (j.contains("values")) {
    if (j.contains("min") || j.contains("max") || j.contains("step"))
      throw ConfigError("give either \"values\" or \"min\"/\"max\"[/\"step\"], not both");
    if (!j["values"].is_array() || j["values"].empty())
      throw ConfigError("\"values\" must be a non-empty array of numbers");
    for (std::size_t i = 0; i < j["values"].size(); ++i)
      d.values.push_back(accept(j["values"][i], "values[" + std::to_string(i) + "]"));
    require_distinct(d.values, "values");
    return d;
  }
  if (!j.contains("min") || !j.contains("max")) throw ConfigError("needs \"values\", or \"min\" and \"max\"");
  d.min = accept(j["min"], "min");
  d.max = accept(j["max"], "max");
  if (d.min > d.max)
    throw ConfigError("min = " + str(d.min) + " > max = " + str(d.max) + "; expected min <= max");
  if (j.contains("step")) {
    const double step = engine::json_number(j["step"], "step");
    if (!(step > 0) || (whole && step != std::floor(step)))
      throw ConfigError("step = " + str(step) + " is invalid; expected step > 0" +
                        (whole ? ", a whole number" : ""));
    d.values = range_values(d.min, d.max, step);
  } else if (whole) {
    throw ConfigError(d.name + " takes whole numbers: give \"values\" or a \"step\"");
  }
  return d;
}

}  // namespace

double Dimension::at_unit(double u) const {
  const double c = std::clamp(u, 0.0, 1.0);
  if (discrete())
    return values[static_cast<std::size_t>(std::lround(c * static_cast<double>(values.size() - 1)))];
  if (log) return std::exp(std::log(min) + c * (std::log(max) - std::log(min)));
  return min + c * (max - min);
}

nlohmann::json Dimension::value_json(double v) const {
  if (!labels.empty()) return labels.at(static_cast<std::size_t>(v));
  return v;
}

std::vector<double> range_values(double min, double max, double step) {
  const double n = std::floor((max - min) / step + 1e-9);
  if (!(n + 1 <= kMaxDimensionValues))
    throw ConfigError("the range " + str(min) + ".." + str(max) + " by " + str(step) + " has " + str(n + 1) +
                      " values; at most " + str(kMaxDimensionValues) + " are accepted");
  std::vector<double> out;
  for (long i = 0; i <= static_cast<long>(n); ++i) {
    const double v = min + i * step;
    // Print-stable values: 0.04 + 2 * 0.01 is 0.060000000000000005; round to 12 significant digits.
    out.push_back(std::stod(str(std::round(v * 1e12) / 1e12)));
    if (out.size() > 1 && out.back() == out[out.size() - 2])
      throw ConfigError("the range " + str(min) + ".." + str(max) + " by " + str(step) + " gives the value " +
                        str(out.back()) +
                        " twice (values are kept to 6 significant digits); accepted: a coarser step");
  }
  return out;
}

Dimension parse_dimension(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw ConfigError(where + ": a dimension must be an object; got " + j.dump());
  if (!j.contains("name") || !j["name"].is_string())
    throw ConfigError(where + ": a dimension needs a \"name\" (a parameter name)");
  Dimension d;
  d.name = j["name"].get<std::string>();
  const std::string at = where + " (" + d.name + ")";
  try {
    const engine::ScenarioField* field = engine::find_scenario_field(d.name);
    if (field && field->kind == engine::FieldKind::text)
      throw ConfigError(d.name + " cannot be a dimension; list presets in \"gaits\"");
    if (field) return parse_field_dimension(j, *field, d);
    const gaits::ParamInfo& info = gaits::param_info(d.name);
    constexpr std::array<std::string_view, 6> kKeys = {"name", "values", "min", "max", "step", "log"};
    for (const auto& [key, v] : j.items())
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
        std::string accepted;
        for (std::string_view k : kKeys) accepted.append(accepted.empty() ? "" : ", ").append(k);
        throw ConfigError("key '" + key + "' is unknown; accepted: " + accepted);
      }
    auto in_range = [&](double v) {
      if (!(v >= info.min && v <= info.max))
        throw ConfigError("value " + str(v) + " is out of range; expected " + str(info.min) +
                          " <= " + d.name + " <= " + str(info.max) + " [" + std::string(info.unit) + "]");
    };
    if (j.contains("values")) {
      if (j.contains("min") || j.contains("max") || j.contains("step"))
        throw ConfigError("give either \"values\" or \"min\"/\"max\"[/\"step\"], not both");
      if (!j["values"].is_array() || j["values"].empty())
        throw ConfigError("\"values\" must be a non-empty array of numbers");
      for (std::size_t i = 0; i < j["values"].size(); ++i) {
        const double v = engine::json_number(j["values"][i], "values[" + std::to_string(i) + "]");
        in_range(v);
        d.values.push_back(v);
      }
      require_distinct(d.values, "values");
      return d;
    }
    if (!j.contains("min") || !j.contains("max"))
      throw ConfigError("needs \"values\", or \"min\" and \"max\"");
    d.min = engine::json_number(j["min"], "min");
    d.max = engine::json_number(j["max"], "max");
    if (d.min > d.max)
      throw ConfigError("min = " + str(d.min) + " > max = " + str(d.max) + "; expected min <= max");
    in_range(d.min);
    in_range(d.max);
    if (j.contains("log")) {
      if (!j["log"].is_boolean()) throw ConfigError("\"log\" must be true or false");
      d.log = j["log"].get<bool>();
      if (d.log && !(d.min > 0)) throw ConfigError("a log range needs min > 0; got min = " + str(d.min));
    }
    if (j.contains("step")) {
      const double step = engine::json_number(j["step"], "step");
      if (!(step > 0)) throw ConfigError("step = " + str(step) + " is invalid; expected step > 0");
      d.values = range_values(d.min, d.max, step);
    }
    return d;
  } catch (const std::invalid_argument& e) {
    throw ConfigError(at + ": " + e.what());
  }
}

nlohmann::json to_json(const Dimension& d) {
  nlohmann::json j = {{"name", d.name}};
  if (!d.labels.empty()) {
    j["values"] = d.labels;
  } else if (d.discrete()) {
    j["values"] = d.values;
  } else {
    j["min"] = d.min;
    j["max"] = d.max;
    if (d.log) j["log"] = true;
  }
  return j;
}

}  // namespace gaitsweep::search
