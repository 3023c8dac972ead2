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
  throw ConfigError(out_of_range_message("", FieldKind::real, field, value, lo, hi, unit));
}

const FieldTable<GaitParams, double>& param_table() {
  // One row per name: range, unit, and how to read and write it (simplified gains write whole gain vectors).
  static const FieldTable<GaitParams, double> table = {
      {.key = "omega_swing",
       .unit = "rad/s",
       .min = 0.0,
       .max = 100 * kPi,
       .help = "swing frequency of the oscillators",
       .get = [](const GaitParams& p) { return p.hopf.omega_swing; },
       .set = [](GaitParams& p, double v) { p.hopf.omega_swing = v; }},
      {.key = "omega_stance",
       .unit = "rad/s",
       .min = 0.0,
       .max = 100 * kPi,
       .help = "stance frequency of the oscillators",
       .get = [](const GaitParams& p) { return p.hopf.omega_stance; },
       .set = [](GaitParams& p, double v) { p.hopf.omega_stance = v; }},
      {.key = "sigma",
       .unit = "rad/(N s)",
       .min = 0.0,
       .max = 10.0,
       .help = "Tegotae feedback gain on each phase from its foot's normal force (0: open loop, the seed's)",
       .written = [](const GaitParams& p) { return p.hopf.sigma != 0.0; },
       .get = [](const GaitParams& p) { return p.hopf.sigma; },
       .set = [](GaitParams& p, double v) { p.hopf.sigma = v; }},
      {.key = "mu",
       .unit = "-",
       .min = 1e-3,
       .max = 4.0,
       .help = "squared target amplitude",
       .get = [](const GaitParams& p) { return p.hopf.mu; },
       .set = [](GaitParams& p, double v) { p.hopf.mu = v; }},
      {.key = "alpha",
       .unit = "1/s",
       .min = 0.0,
       .max = 1000.0,
       .help = "convergence rate to the limit cycle",
       .get = [](const GaitParams& p) { return p.hopf.alpha; },
       .set = [](GaitParams& p, double v) { p.hopf.alpha = v; }},
      {.key = "w",
       .unit = "1/s",
       .min = 0.0,
       .max = 10.0,
       .help = "coupling weight",
       .get = [](const GaitParams& p) { return p.hopf.w; },
       .set = [](GaitParams& p, double v) { p.hopf.w = v; }},
      {.key = "d_step",
       .unit = "m",
       .min = 0.0,
       .max = 0.15,
       .help = "step length",
       .get = [](const GaitParams& p) { return p.foot.d_step; },
       .set = [](GaitParams& p, double v) { p.foot.d_step = v; }},
      {.key = "h",
       .unit = "m",
       .min = 0.1,
       .max = 0.35,
       .help = "nominal robot height",
       .get = [](const GaitParams& p) { return p.foot.h; },
       .set = [](GaitParams& p, double v) { p.foot.h = v; }},
      {.key = "g_c",
       .unit = "m",
       .min = 0.0,
       .max = 0.15,
       .help = "ground clearance in swing",
       .get = [](const GaitParams& p) { return p.foot.g_c; },
       .set = [](GaitParams& p, double v) { p.foot.g_c = v; }},
      {.key = "g_p",
       .unit = "m",
       .min = 0.0,
       .max = 0.1,
       .help = "ground penetration in stance",
       .get = [](const GaitParams& p) { return p.foot.g_p; },
       .set = [](GaitParams& p, double v) { p.foot.g_p = v; }},
      {.key = "G_p_joint",
       .unit = "N m/rad",
       .min = 0.0,
       .max = 2000.0,
       .help = "simplified joint stiffness: K_p = [2G, G, G]",
       .get = [](const GaitParams& p) { return p.joint_gains.kp[1]; },
       .set = [](GaitParams& p, double v) { p.joint_gains.kp = simplified_joint_gains(v, 0).kp; }},
      {.key = "G_d_joint",
       .unit = "N m s/rad",
       .min = 0.0,
       .max = 100.0,
       .help = "simplified joint damping: K_d = [G, G/4, G/4]",
       .get = [](const GaitParams& p) { return p.joint_gains.kd[0]; },
       .set = [](GaitParams& p, double v) { p.joint_gains.kd = simplified_joint_gains(0, v).kd; }},
      {.key = "G_p_cart",
       .unit = "N/m",
       .min = 0.0,
       .max = 20000.0,
       .help = "simplified Cartesian stiffness: K_p = 2G I",
       .get = [](const GaitParams& p) { return p.cartesian_gains.kp[0] / 2; },
       .set = [](GaitParams& p, double v) { p.cartesian_gains.kp = simplified_cartesian_gains(v, 0).kp; }},
      {.key = "G_d_cart",
       .unit = "N s/m",
       .min = 0.0,
       .max = 1000.0,
       .help = "simplified Cartesian damping: K_d = G I",
       .get = [](const GaitParams& p) { return p.cartesian_gains.kd[0]; },
       .set = [](GaitParams& p, double v) { p.cartesian_gains.kd = simplified_cartesian_gains(0, v).kd; }},
      {.key = "k_att",
       .unit = "N/m",
       .min = 0.0,
       .max = 2000.0,
       .help = "attitude VMC stiffness (0 = off)",
       .get = [](const GaitParams& p) { return p.k_att; },
       .set = [](GaitParams& p, double v) { p.k_att = v; }},
      {.key = "d_att",
       .unit = "N s/m",
       .min = 0.0,
       .max = 2000.0,
       .help = "attitude VMC damping (our extension; 0 = the seed's springs only)",
       .get = [](const GaitParams& p) { return p.d_att; },
       .set = [](GaitParams& p, double v) { p.d_att = v; }},
      {.key = "psi_target",
       .unit = "rad",
       .min = -kPi,
       .max = kPi,
       .help = "heading VMC target yaw",
       .get = [](const GaitParams& p) { return p.psi_target; },
       .set = [](GaitParams& p, double v) { p.psi_target = v; }},
      {.key = "k_heading",
       .unit = "N",
       .min = 0.0,
       .max = 200.0,
       .help = "heading VMC force amplitude",
       .get = [](const GaitParams& p) { return p.k_heading; },
       .set = [](GaitParams& p, double v) { p.k_heading = v; }},
      {.key = "dir_alpha",
       .unit = "-",
       .min = -1.0,
       .max = 1.0,
       .help = "eq. 11 forward weight (diagonal direction)",
       .get = [](const GaitParams& p) { return p.foot.dir_alpha; },
       .set = [](GaitParams& p, double v) { p.foot.dir_alpha = v; }},
      {.key = "dir_beta",
       .unit = "-",
       .min = -1.0,
       .max = 1.0,
       .help = "eq. 11 lateral weight (diagonal direction)",
       .get = [](const GaitParams& p) { return p.foot.dir_beta; },
       .set = [](GaitParams& p, double v) { p.foot.dir_beta = v; }},
      {.key = "r0_min",
       .unit = "-",
       .min = 0.0,
       .max = 2.0,
       .help = "lower bound of the initial amplitudes",
       .get = [](const GaitParams& p) { return p.r0_min; },
       .set = [](GaitParams& p, double v) { p.r0_min = v; }},
      {.key = "r0_max",
       .unit = "-",
       .min = 0.0,
       .max = 2.0,
       .help = "upper bound of the initial amplitudes",
       .get = [](const GaitParams& p) { return p.r0_max; },
       .set = [](GaitParams& p, double v) { p.r0_max = v; }},
  };
  return table;
}

const ParamInfo& param_info(std::string_view name) {
  if (const ParamInfo* f = find_field(param_table(), name)) return *f;
  throw ConfigError("parameter '" + std::string(name) +
                    "' is unknown; accepted: " + field_keys(param_table()));
}

void set_param(GaitParams& p, std::string_view name, double v) {
  const ParamInfo& info = param_info(name);
  gaits::require_in_range("", info, v);
  info.set(p, v);
}

double get_param(const GaitParams& p, std::string_view name) {
  return param_info(name).get(p);
}

void validate(const GaitParams& p) {
  validate_fields("", param_table(), p);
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
