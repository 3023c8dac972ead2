#include "engine/run_result_json.hpp"

#include <cmath>

#include "engine/config_error.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"

namespace gaitsweep::engine {
namespace {

nlohmann::json opt(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json finite(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(finite(v[i]));
  return a;
}

}  // namespace

nlohmann::json to_json(const RunResult& r) {
  nlohmann::json j;
  j["status"] = std::string(to_string(r.status));
  if (r.status == RunStatus::failed) j["failure"] = r.failure;
  j["t_end"] = finite(r.t_end);
  j["steps"] = r.steps;
  j["v_base"] = finite(r.v_base);
  j["v_forward"] = finite(r.v_forward);
  j["displacement_x"] = finite(r.displacement_x);
  j["displacement_y"] = finite(r.displacement_y);
  j["final_yaw"] = finite(r.final_yaw);
  j["x0"] = vec(r.x0);
  j["xf"] = vec(r.xf);
  j["stance_time"] = opt(r.stance_time);
  j["swing_time"] = opt(r.swing_time);
  j["duty_cycle"] = opt(r.duty_cycle);
  j["duty_ratio"] = opt(r.duty_ratio);
  nlohmann::json legs = nlohmann::json::array();
  for (int i = 0; i < 4; ++i)
    legs.push_back({{"leg", gaits::kLegNames[i]},
                    {"stance_time", opt(r.legs[i].stance)},
                    {"swing_time", opt(r.legs[i].swing)},
                    {"stance_count", r.legs[i].stance_count},
                    {"swing_count", r.legs[i].swing_count}});
  j["legs"] = legs;
  j["cot"] = opt(r.cot);
  j["cot_mass"] = r.cot_mass;
  j["cot_g"] = r.cot_g;
  j["energy"] = finite(r.energy);
  j["mean_power"] = finite(r.mean_power);
  const char* axes[3] = {"dx", "dy", "dz"};
  const char* joints[3] = {"dq0", "dq1", "dq2"};
  for (int a = 0; a < 3; ++a) {
    j[std::string(axes[a]) + "_L0"] = finite(r.foot_error_L0[a]);
    j[std::string(joints[a]) + "_L0"] = finite(r.joint_error_L0[a]);
    j[axes[a]] = finite(r.foot_error_mean[a]);
    j[joints[a]] = finite(r.joint_error_mean[a]);
  }
  j["o_bv"] = finite(r.o_bv);
  j["o_fw"] = finite(r.o_fw);
  j["o_fb"] = finite(r.o_fb);
  j["w_fb"] = r.w_fb;
  j["w_fall"] = r.w_fall;
  j["objective"] = finite(r.objective);
  j["fallen"] = r.fallen;
  j["fall_time"] = opt(r.fall_time);
  j["fallen_eq18"] = r.fallen_eq18;
  j["eq18_time"] = opt(r.eq18_time);
  j["roll_mean"] = finite(r.roll_mean);
  j["roll_std"] = finite(r.roll_std);
  j["roll_max_abs"] = finite(r.roll_max_abs);
  j["pitch_mean"] = finite(r.pitch_mean);
  j["pitch_std"] = finite(r.pitch_std);
  j["pitch_max_abs"] = finite(r.pitch_max_abs);
  j["yaw_error_mean"] = opt(r.yaw_error_mean);
  j["yaw_error_final"] = opt(r.yaw_error_final);
  j["heading_settle_time"] = opt(r.heading_settle_time);
  j["vmc_fraction"] = finite(r.vmc_fraction);
  j["tau_mean_abs"] = vec(r.tau_mean_abs);
  j["tau_peak"] = vec(r.tau_peak);
  j["saturation_time"] = finite(r.saturation_time);
  j["ik_clamped_steps"] = r.ik_clamped_steps;
  return j;
}

nlohmann::json to_json(const Scenario& s) {
  return {{"preset", s.preset},
          {"terrain", std::string(to_string(s.terrain))},
          {"payload", s.payload_mass},
          {"friction", s.ground_friction},
          {"iterations", s.solver_iterations},
          {"duration", s.duration},
          {"dt", s.dt},
          {"seed", s.seed},
          {"stop_on_fall", s.stop_on_fall},
          {"merge_fixed_links", s.merge_fixed_links},
          {"objective", {{"w_bv", s.objective.w_bv}, {"w_fw", s.objective.w_fw}, {"w_fb", s.objective.w_fb}}},
          {"cot", {{"mass", s.cot.mass}, {"g", s.cot.g}}},
          {"params", params_to_json(s.params)}};
}

void apply_scenario_json(Scenario& s, const nlohmann::json& o, std::string_view where) {
  const std::string at = std::string(where) + ": ";
  if (!o.is_object()) throw ConfigError(at + "a scenario must be a JSON object; got " + o.dump());
  auto number = [&](const nlohmann::json& v, const std::string& key) {
    try {
      return json_number(v, key);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at + e.what());
    }
  };
  // A preset resets the parameters; then "params" and any flat parameter keys ("controller", "g_c", ...)
  // apply.
  if (o.contains("preset")) {
    if (!o["preset"].is_string()) throw ConfigError(at + "preset must be a string");
    s.preset = o["preset"].get<std::string>();
    try {
      s.params = preset_params(s.preset);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at + e.what());
    }
  }
  nlohmann::json flat_params = nlohmann::json::object();
  for (const auto& [key, v] : o.items()) {
    if (key == "preset") {
      continue;
    } else if (key == "terrain") {
      if (!v.is_string()) throw ConfigError(at + "terrain must be a string (flat or boxes)");
      try {
        s.terrain = terrain_from_string(v.get<std::string>());
      } catch (const std::invalid_argument& e) {
        throw ConfigError(at + e.what());
      }
    } else if (key == "payload") {
      s.payload_mass = number(v, key);
    } else if (key == "friction") {
      s.ground_friction = number(v, key);
    } else if (key == "iterations") {
      if (!v.is_number_integer()) throw ConfigError(at + "iterations must be an integer");
      s.solver_iterations = v.get<int>();
    } else if (key == "duration") {
      s.duration = number(v, key);
    } else if (key == "dt") {
      s.dt = number(v, key);
    } else if (key == "seed") {
      if (!v.is_number_integer() ||
          (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0))
        throw ConfigError(at + "seed must be a non-negative integer; got " + v.dump());
      s.seed = v.get<std::uint64_t>();
    } else if (key == "stop_on_fall") {
      if (!v.is_boolean()) throw ConfigError(at + "stop_on_fall must be true or false");
      s.stop_on_fall = v.get<bool>();
    } else if (key == "merge_fixed_links") {
      if (!v.is_boolean()) throw ConfigError(at + "merge_fixed_links must be true or false");
      s.merge_fixed_links = v.get<bool>();
    } else if (key == "objective") {
      if (!v.is_object()) throw ConfigError(at + "objective must be an object {w_bv, w_fw, w_fb}");
      for (const auto& [k, w] : v.items()) {
        if (k == "w_bv")
          s.objective.w_bv = number(w, "objective.w_bv");
        else if (k == "w_fw")
          s.objective.w_fw = number(w, "objective.w_fw");
        else if (k == "w_fb")
          s.objective.w_fb = number(w, "objective.w_fb");
        else
          throw ConfigError(at + "objective." + k + " is unknown; accepted: w_bv, w_fw, w_fb");
      }
    } else if (key == "cot") {
      if (!v.is_object()) throw ConfigError(at + "cot must be an object {mass, g}");
      for (const auto& [k, w] : v.items()) {
        if (k == "mass")
          s.cot.mass = number(w, "cot.mass");
        else if (k == "g")
          s.cot.g = number(w, "cot.g");
        else
          throw ConfigError(at + "cot." + k + " is unknown; accepted: mass, g");
      }
    } else if (key == "params") {
      apply_params_json(s.params, v, std::string(where) + " params");
    } else {
      flat_params[key] = v;
    }
  }
  try {
    apply_params_json(s.params, flat_params, where);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string(e.what()) +
                      " (scenario keys: preset, terrain, payload, friction, iterations, duration, dt, seed, "
                      "stop_on_fall, merge_fixed_links, objective, cot, params)");
  }
}

}  // namespace gaitsweep::engine
