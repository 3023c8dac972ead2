#include "gaits/gait_params.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "gaits/config_error.hpp"
#include "gaits/leg_kinematics.hpp"

namespace gaitsweep::gaits {
namespace {
constexpr double kPi = std::numbers::pi;

}  // namespace

void require_in_range(std::string_view field, double value, double lo, double hi, std::string_view unit) {
  if (value >= lo && value <= hi) return;
  std::ostringstream s;
  s << field << " = " << value << " is out of range; expected " << lo << " <= " << field << " <= " << hi;
  if (!unit.empty()) s << " [" << unit << "]";
  throw ConfigError(s.str());
}

std::string_view to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::joint:
      return "joint";
    case ControllerKind::cartesian:
      return "cartesian";
    case ControllerKind::both:
      return "both";
  }
  return "cartesian";
}

ControllerKind controller_from_string(std::string_view name) {
  for (ControllerKind k : {ControllerKind::joint, ControllerKind::cartesian, ControllerKind::both})
    if (to_string(k) == name) return k;
  throw ConfigError("controller = '" + std::string(name) + "' is unknown; accepted: joint, cartesian, both");
}

const std::vector<ParamInfo>& param_table() {
  // One row per name: range, unit, and how to read and write it (simplified gains write whole gain vectors).
  static const std::vector<ParamInfo> table = {
      {"omega_swing", "rad/s", 0.0, 100 * kPi, "swing frequency of the oscillators",
       [](const GaitParams& p) { return p.hopf.omega_swing; },
       [](GaitParams& p, double v) { p.hopf.omega_swing = v; }},
      {"omega_stance", "rad/s", 0.0, 100 * kPi, "stance frequency of the oscillators",
       [](const GaitParams& p) { return p.hopf.omega_stance; },
       [](GaitParams& p, double v) { p.hopf.omega_stance = v; }},
      {"mu", "-", 1e-3, 4.0, "squared target amplitude", [](const GaitParams& p) { return p.hopf.mu; },
       [](GaitParams& p, double v) { p.hopf.mu = v; }},
      {"alpha", "1/s", 0.0, 1000.0, "convergence rate to the limit cycle",
       [](const GaitParams& p) { return p.hopf.alpha; }, [](GaitParams& p, double v) { p.hopf.alpha = v; }},
      {"w", "1/s", 0.0, 10.0, "coupling weight", [](const GaitParams& p) { return p.hopf.w; },
       [](GaitParams& p, double v) { p.hopf.w = v; }},
      {"d_step", "m", 0.0, 0.15, "step length", [](const GaitParams& p) { return p.foot.d_step; },
       [](GaitParams& p, double v) { p.foot.d_step = v; }},
      {"h", "m", 0.1, 0.35, "nominal robot height", [](const GaitParams& p) { return p.foot.h; },
       [](GaitParams& p, double v) { p.foot.h = v; }},
      {"g_c", "m", 0.0, 0.15, "ground clearance in swing", [](const GaitParams& p) { return p.foot.g_c; },
       [](GaitParams& p, double v) { p.foot.g_c = v; }},
      {"g_p", "m", 0.0, 0.1, "ground penetration in stance", [](const GaitParams& p) { return p.foot.g_p; },
       [](GaitParams& p, double v) { p.foot.g_p = v; }},
      {"G_p_joint", "N m/rad", 0.0, 2000.0, "simplified joint stiffness: K_p = [2G, G, G]",
       [](const GaitParams& p) { return p.joint_gains.kp[1]; },
       [](GaitParams& p, double v) { p.joint_gains.kp = simplified_joint_gains(v, 0).kp; }},
      {"G_d_joint", "N m s/rad", 0.0, 100.0, "simplified joint damping: K_d = [G, G/4, G/4]",
       [](const GaitParams& p) { return p.joint_gains.kd[0]; },
       [](GaitParams& p, double v) { p.joint_gains.kd = simplified_joint_gains(0, v).kd; }},
      {"G_p_cart", "N/m", 0.0, 20000.0, "simplified Cartesian stiffness: K_p = 2G I",
       [](const GaitParams& p) { return p.cartesian_gains.kp[0] / 2; },
       [](GaitParams& p, double v) { p.cartesian_gains.kp = simplified_cartesian_gains(v, 0).kp; }},
      {"G_d_cart", "N s/m", 0.0, 1000.0, "simplified Cartesian damping: K_d = G I",
       [](const GaitParams& p) { return p.cartesian_gains.kd[0]; },
       [](GaitParams& p, double v) { p.cartesian_gains.kd = simplified_cartesian_gains(0, v).kd; }},
      {"k_att", "N/m", 0.0, 2000.0, "attitude VMC stiffness (0 = off)",
       [](const GaitParams& p) { return p.k_att; }, [](GaitParams& p, double v) { p.k_att = v; }},
      {"d_att", "N s/m", 0.0, 2000.0, "attitude VMC damping (our extension; 0 = the seed's springs only)",
       [](const GaitParams& p) { return p.d_att; }, [](GaitParams& p, double v) { p.d_att = v; }},
      {"psi_target", "rad", -kPi, kPi, "heading VMC target yaw",
       [](const GaitParams& p) { return p.psi_target; }, [](GaitParams& p, double v) { p.psi_target = v; }},
      {"k_heading", "N", 0.0, 200.0, "heading VMC force amplitude",
       [](const GaitParams& p) { return p.k_heading; }, [](GaitParams& p, double v) { p.k_heading = v; }},
      {"dir_alpha", "-", -1.0, 1.0, "eq. 11 forward weight (diagonal direction)",
       [](const GaitParams& p) { return p.foot.dir_alpha; },
       [](GaitParams& p, double v) { p.foot.dir_alpha = v; }},
      {"dir_beta", "-", -1.0, 1.0, "eq. 11 lateral weight (diagonal direction)",
       [](const GaitParams& p) { return p.foot.dir_beta; },
       [](GaitParams& p, double v) { p.foot.dir_beta = v; }},
      {"r0_min", "-", 0.0, 2.0, "lower bound of the initial amplitudes",
       [](const GaitParams& p) { return p.r0_min; }, [](GaitParams& p, double v) { p.r0_min = v; }},
      {"r0_max", "-", 0.0, 2.0, "upper bound of the initial amplitudes",
       [](const GaitParams& p) { return p.r0_max; }, [](GaitParams& p, double v) { p.r0_max = v; }},
  };
  return table;
}

const ParamInfo& param_info(std::string_view name) {
  for (const ParamInfo& p : param_table())
    if (p.name == name) return p;
  std::string names;
  for (const ParamInfo& p : param_table()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  throw ConfigError("parameter '" + std::string(name) + "' is unknown; accepted: " + names);
}

void set_param(GaitParams& p, std::string_view name, double v) {
  const ParamInfo& info = param_info(name);
  require_in_range(info.name, v, info.min, info.max, info.unit);
  info.set(p, v);
}

double get_param(const GaitParams& p, std::string_view name) {
  return param_info(name).get(p);
}

void validate(const GaitParams& p) {
  for (const ParamInfo& info : param_table())
    require_in_range(info.name, info.get(p), info.min, info.max, info.unit);
  if (p.r0_min > p.r0_max) {
    std::ostringstream s;
    s << "r0_min = " << p.r0_min << " exceeds r0_max = " << p.r0_max << "; expected r0_min <= r0_max";
    throw ConfigError(s.str());
  }
  const char* gain_names[3] = {"hip", "thigh", "calf"};
  for (int j = 0; j < 3; ++j) {
    require_in_range(std::string("kp_joint.") + gain_names[j], p.joint_gains.kp[j], 0, 4000, "N m/rad");
    require_in_range(std::string("kd_joint.") + gain_names[j], p.joint_gains.kd[j], 0, 200, "N m s/rad");
    require_in_range(std::string("kp_cart.") + "xyz"[j], p.cartesian_gains.kp[j], 0, 40000, "N/m");
    require_in_range(std::string("kd_cart.") + "xyz"[j], p.cartesian_gains.kd[j], 0, 1000, "N s/m");
  }
  validate_phase_offsets(p.phi);

  // Every foot target over one cycle at the limit-cycle amplitude must lie in the leg's workspace.
  const double r = std::sqrt(p.hopf.mu);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int k = 0; k < 64; ++k) {
      const double theta = 2 * kPi * k / 64;
      const Eigen::Vector3d target = foot_position(p.foot, r, theta, kSideSign[leg]);
      const IkResult ik = leg_ik(target, kSideSign[leg]);
      if (!ik.reachable || ik.q[2] > kCalfUpper + 1e-9 || ik.q[2] < kCalfLower - 1e-9) {
        std::ostringstream s;
        s << "foot target (" << target.x() << ", " << target.y() << ", " << target.z() << ") m of leg "
          << kLegNames[leg] << " at theta = " << theta
          << " rad is out of reach; lower h, d_step, g_c or g_p (the leg reaches 0.089..0.359 m from the "
             "thigh joint)";
        throw ConfigError(s.str());
      }
    }
}

}  // namespace gaitsweep::gaits
