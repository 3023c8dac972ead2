#include "engine/params_json.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <regex>
#include <string>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"

namespace gaitsweep::engine {
namespace {

Eigen::Vector3d vector3(const nlohmann::json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 3)
    throw ConfigError(field + " must be an array of 3 numbers (hip, thigh, calf or x, y, z); got " +
                      v.dump());
  return {json_number(v[0], field + "[0]"), json_number(v[1], field + "[1]"),
          json_number(v[2], field + "[2]")};
}

nlohmann::json to_json(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace

double json_number(const nlohmann::json& value, std::string_view field) {
  if (value.is_number()) {
    const double v = value.get<double>();
    if (!std::isfinite(v)) throw ConfigError(std::string(field) + " must be finite");
    return v;
  }
  if (value.is_string()) {
    static const std::regex times_pi(R"(^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*\*?\s*pi\s*$)");
    static const std::regex pi_over(R"(^\s*([-+]?)pi\s*/\s*(\d+\.?\d*)\s*$)");
    static const std::regex just_pi(R"(^\s*([-+]?)pi\s*$)");
    const std::string s = value.get<std::string>();
    std::smatch m;
    // strtod, not stod: "1e400pi" overflows to inf (refused below) instead of throwing out_of_range.
    auto real = [](const std::string& t) { return std::strtod(t.c_str(), nullptr); };
    double v = std::numeric_limits<double>::quiet_NaN();
    if (std::regex_match(s, m, times_pi))
      v = real(m[1]) * std::numbers::pi;
    else if (std::regex_match(s, m, pi_over))
      v = (m[1] == "-" ? -1 : 1) * std::numbers::pi / real(m[2]);
    else if (std::regex_match(s, m, just_pi))
      v = (m[1] == "-" ? -1 : 1) * std::numbers::pi;
    if (std::isfinite(v)) return v;
    if (!std::isnan(v) || std::regex_match(s, m, pi_over))
      throw ConfigError(std::string(field) + " = " + value.dump() + " is not a finite number");
  }
  throw ConfigError(std::string(field) + " = " + value.dump() +
                    " is not a number; expected a number or a multiple of pi such as \"16pi\" or \"pi/8\"");
}

void apply_params_json(gaits::GaitParams& p, const nlohmann::json& object, std::string_view where) {
  const std::string at = std::string(where) + ": ";
  if (!object.is_object()) throw ConfigError(at + "parameters must be a JSON object; got " + object.dump());
  // gait first: it resets phi to the gait's matrix, which an explicit "phi" may then override.
  if (object.contains("gait")) {
    if (!object["gait"].is_string()) throw ConfigError(at + "gait must be a string");
    p.gait = engine::parse_enum<gaits::Gait>("gait", object["gait"].get<std::string>());
    if (p.gait != gaits::Gait::custom) p.phi = gaits::phase_offsets(p.gait);
  }
  for (const auto& [key, value] : object.items()) {
    try {
      if (key == "gait") {
        continue;
      } else if (key == "controller" || key == "direction" || key == "integrator") {
        if (!value.is_string()) throw ConfigError(key + " must be a string");
        const std::string v = value.get<std::string>();
        if (key == "controller")
          p.controller = parse_enum<gaits::ControllerKind>(key, v);
        else if (key == "direction")
          p.foot.direction = parse_enum<gaits::Direction>(key, v);
        else
          p.integrator = parse_enum<gaits::Integrator>(key, v);
      } else if (key == "heading_control") {
        if (!value.is_boolean()) throw ConfigError("heading_control must be true or false");
        p.heading_control = value.get<bool>();
      } else if (key == "kp_joint") {
        p.joint_gains.kp = vector3(value, key);
      } else if (key == "kd_joint") {
        p.joint_gains.kd = vector3(value, key);
      } else if (key == "kp_cart") {
        p.cartesian_gains.kp = vector3(value, key);
      } else if (key == "kd_cart") {
        p.cartesian_gains.kd = vector3(value, key);
      } else if (key == "phi") {
        if (!value.is_array() || value.size() != 4)
          throw ConfigError("phi must be a 4x4 array of phase offsets [rad]");
        for (int i = 0; i < 4; ++i) {
          if (!value[i].is_array() || value[i].size() != 4)
            throw ConfigError("phi must be a 4x4 array of phase offsets [rad]");
          for (int j = 0; j < 4; ++j)
            p.phi(i, j) =
                json_number(value[i][j], "phi[" + std::to_string(i) + "][" + std::to_string(j) + "]");
        }
      } else {
        (void)gaits::param_info(key);  // unknown keys: the error lists every accepted name
        gaits::set_param(p, key, json_number(value, key));
      }
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at + e.what());
    }
  }
}

nlohmann::json params_to_json(const gaits::GaitParams& p) {
  nlohmann::json j;
  j["gait"] = name_of(p.gait);
  j["controller"] = name_of(p.controller);
  j["direction"] = name_of(p.foot.direction);
  j["integrator"] = name_of(p.integrator);
  j["heading_control"] = p.heading_control;
  for (const gaits::ParamInfo& info : gaits::param_table()) {
    const std::string_view n = info.key;
    if (n.starts_with("G_")) continue;               // the gain vectors below are the full truth
    if (info.written && !info.written(p)) continue;  // a field added later, at its default: as before it
    j[std::string(n)] = gaits::get_param(p, n);
  }
  j["kp_joint"] = to_json(p.joint_gains.kp);
  j["kd_joint"] = to_json(p.joint_gains.kd);
  j["kp_cart"] = to_json(p.cartesian_gains.kp);
  j["kd_cart"] = to_json(p.cartesian_gains.kd);
  nlohmann::json phi = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) phi.push_back({p.phi(i, 0), p.phi(i, 1), p.phi(i, 2), p.phi(i, 3)});
  j["phi"] = phi;
  return j;
}

}  // namespace gaitsweep::engine
