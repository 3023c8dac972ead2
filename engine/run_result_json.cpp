#include "engine/run_result_json.hpp"

#include <cmath>

#include "gaits/legs.hpp"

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

}  // namespace gaitsweep::engine
