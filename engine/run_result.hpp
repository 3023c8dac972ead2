#pragma once
// Everything one run measured, in the seed's terms (section II.D, eq. 16-18 and 27). A quantity that is
// undefined for a run (a duty ratio without a complete swing, a CoT without displacement) is empty, never
// NaN.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gaits/legs.hpp"

namespace gaitsweep::engine {

enum class RunStatus {
  finished,  ///< ran the whole duration without falling
  fallen,    ///< the framework's fall rule fired (R22 < 0.85 or trunk z < 0.18 m)
  failed,    ///< the simulation blew up; see failure
};
/// The statuses' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 3> enum_names(RunStatus) {
  return {"finished", "fallen", "failed"};
}

struct LegTiming {
  std::optional<double> stance;  ///< mean stance duration T_stance [s]
  std::optional<double> swing;   ///< mean swing duration T_swing [s]
  int stance_count = 0,
      swing_count = 0;  ///< complete phases measured (partial first and last ones are dropped)
};

/// One segment of a gait schedule (gaits/gait_schedule.hpp), measured on its own.
struct SegmentResult {
  std::string label;                ///< what the segment ran
  double t_start = 0, t_end = 0;    ///< [s]
  std::optional<double> v_command;  ///< the commanded speed that chose it [m/s]
  double v_forward = 0;             ///< forward displacement over the segment / its length [m/s]
  double v_base = 0;                ///< ||displacement|| / length [m/s]
  double energy = 0;                ///< sum |q_dot tau| dt over the segment [J]
  std::optional<double> cot;        ///< eq. 27 over the segment
  bool fell = false;                ///< the framework's fall rule first fired in this segment
  bool fell_in_switch = false;      ///< ... within the blend into it or the second after
  /// How far FL, RR and RL run behind FR in their cycles [rad, 0..2π): the circular mean over the segment's
  /// settled second half of cycle_phase(theta_j) - cycle_phase(theta_FR) (gaits/hopf.hpp), footfall timing.
  Eigen::Vector3d phase_lag = Eigen::Vector3d::Zero();
  std::string nearest_gait;   ///< the seed gait whose eq. 2-7 row phi(0, .) is closest to phase_lag
  double phase_distance = 0;  ///< sum over the three legs of |wrap_pi(lag - phi(0, j))| to it [rad]
};

struct RunResult {
  RunStatus status = RunStatus::finished;
  std::string failure;  ///< reason when status == failed
  double t_end = 0.0;   ///< simulated time reached [s]
  long steps = 0;
  /// Of `steps`, those taken over from an earlier run's end state instead of simulated again
  /// (engine/continuation_store.hpp). Not a result: never written, so a continued run's record is the same
  /// as a re-simulated one's.
  long continued_steps = 0;

  // Motion of the trunk origin.
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero(), xf = Eigen::Vector3d::Zero();  ///< [m]
  double v_base = 0.0;          ///< ||x_f - x_0|| / T [m/s] (eq. 27)
  double v_forward = 0.0;       ///< (x_f - x_0).x / T [m/s]
  double displacement_x = 0.0;  ///< forward displacement [m]
  double displacement_y = 0.0;  ///< lateral drift [m]
  double final_yaw = 0.0;       ///< [rad]

  // Footfall timing from the contact flags.
  gaits::PerLeg<LegTiming> legs{};
  std::optional<double> stance_time, swing_time;  ///< averaged over legs [s]
  /// The gait period T = T_stance + T_swing [s]; the seed (and the JSON key) call it the "duty cycle".
  std::optional<double> period_T;
  std::optional<double> duty_ratio;  ///< D = T_stance / T_swing, mean over legs [-]

  // Energy.
  std::optional<double> cot;  ///< eq. 27 [-]
  double cot_mass = 12.0;     ///< m used in eq. 27 [kg]
  double cot_g = 9.81;        ///< g used in eq. 27 [m/s^2]
  double energy = 0.0;        ///< sum |q_dot tau| dt [J]
  double mean_power = 0.0;    ///< [W]

  // Tracking: mean absolute error over time.
  Eigen::Vector3d foot_error_L0 = Eigen::Vector3d::Zero();     ///< (dx, dy, dz) of L0 [m]
  Eigen::Vector3d foot_error_mean = Eigen::Vector3d::Zero();   ///< averaged over legs [m]
  Eigen::Vector3d joint_error_L0 = Eigen::Vector3d::Zero();    ///< (dq0, dq1, dq2) of L0 [rad]
  Eigen::Vector3d joint_error_mean = Eigen::Vector3d::Zero();  ///< [rad]

  // Objective (eq. 16-18).
  double o_bv = 0.0, o_fw = 0.0, o_fb = 0.0;  ///< mean base velocity, forward displacement, synchrony counter
  double w_fb = 0.0;                          ///< eq. 17 weight actually applied
  double w_fall = 1.0;                        ///< eq. 18
  double objective = 0.0;

  // Falls.
  bool fallen = false;              ///< framework rule
  std::optional<double> fall_time;  ///< first time it fired [s]
  bool fallen_eq18 = false;         ///< z < 0.13 or z > 0.65 at some step
  std::optional<double> eq18_time;  ///< [s]

  // Attitude and heading.
  double roll_mean = 0, roll_std = 0, roll_max_abs = 0;     ///< [rad]
  double pitch_mean = 0, pitch_std = 0, pitch_max_abs = 0;  ///< [rad]
  std::optional<double> yaw_error_mean;       ///< mean |psi_target - psi| with heading control [rad]
  std::optional<double> yaw_error_final;      ///< [rad]
  std::optional<double> heading_settle_time;  ///< from then on |psi_target - psi| < 0.05 rad [s]
  double vmc_fraction = 0.0;                  ///< fraction of steps VMC acted [-]

  // Actuation.
  gaits::Vector12d tau_mean_abs = gaits::Vector12d::Zero();  ///< [N m]
  gaits::Vector12d tau_peak = gaits::Vector12d::Zero();      ///< [N m]
  double saturation_time = 0.0;                              ///< time any motor sat at the torque limit [s]
  long ik_clamped_steps = 0;  ///< steps with at least one foot target out of reach

  /// With a gait schedule: each segment's own metrics, in order; empty otherwise.
  std::vector<SegmentResult> segments;
};

/// A run that failed (its simulation blew up, or it threw): status failed with its reason, no metrics, the
/// objective 0 as eq. 18 scores a fall (w_fall = 0). The one way a failed result is made.
[[nodiscard]] inline RunResult failed_run(std::string reason, double t_end = 0.0, long steps = 0) {
  RunResult r;
  r.status = RunStatus::failed;
  r.failure = std::move(reason);
  r.t_end = t_end;
  r.steps = steps;
  r.w_fall = 0.0;
  r.objective = 0.0;
  return r;
}

}  // namespace gaitsweep::engine
