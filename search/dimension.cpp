#include "search/dimension.hpp"

#include <cmath>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/params_json.hpp"
#include "gaits/gait_params.hpp"

namespace gaitsweep::search {
namespace {
using engine::ConfigError;

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

std::vector<double> range_values(double min, double max, double step) {
  const double n = std::floor((max - min) / step + 1e-9);
  std::vector<double> out;
  for (long i = 0; i <= static_cast<long>(n); ++i) {
    const double v = min + i * step;
    // Print-stable values: 0.04 + 2 * 0.01 is 0.060000000000000005; round to 12 significant digits.
    out.push_back(std::stod(str(std::round(v * 1e12) / 1e12)));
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
    const gaits::ParamInfo& info = gaits::param_info(d.name);
    for (const auto& [key, v] : j.items())
      if (key != "name" && key != "values" && key != "min" && key != "max" && key != "step" && key != "log")
        throw ConfigError("key '" + key + "' is unknown; accepted: name, values, min, max, step, log");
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
      if (d.values.size() > 1000000) throw ConfigError("the range has more than a million values");
    }
    return d;
  } catch (const std::invalid_argument& e) {
    throw ConfigError(at + ": " + e.what());
  }
}

nlohmann::json to_json(const Dimension& d) {
  nlohmann::json j = {{"name", d.name}};
  if (d.discrete()) {
    j["values"] = d.values;
  } else {
    j["min"] = d.min;
    j["max"] = d.max;
    if (d.log) j["log"] = true;
  }
  return j;
}

}  // namespace gaitsweep::search
