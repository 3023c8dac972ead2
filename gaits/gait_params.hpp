#pragma once
// Everything a gait run varies: oscillator, foot mapping, tracker gains, VMC. One value type, validated once.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "gaits/field.hpp"
#include "gaits/foot_mapping.hpp"
#include "gaits/gait.hpp"
#include "gaits/hopf.hpp"
#include "gaits/pd_control.hpp"

namespace gaitsweep::gaits {

enum class ControllerKind { joint, cartesian, both };

/// The trackers' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 3> enum_names(ControllerKind) {
  return {"joint", "cartesian", "both"};
}

struct GaitParams {
  Gait gait = Gait::trot;
  PhaseOffsets phi = phase_offsets(Gait::trot);
  HopfParams hopf;
  Integrator integrator = Integrator::euler;
  double r0_min = 0.0, r0_max = 0.1;  ///< initial amplitude range (framework U[0, 0.1); seed text [0, 1])
  FootMappingParams foot;
  ControllerKind controller = ControllerKind::cartesian;
  JointGains joint_gains;
  CartesianGains cartesian_gains;
  double k_att = 0.0;  ///< attitude VMC spring stiffness k_att,z [N/m]; 0 switches it off
  double d_att = 0.0;  ///< attitude VMC damper in parallel with the springs [N s/m] (our extension; seed: 0)
  bool heading_control = false;  ///< heading VMC (eq. 24) on/off
  double psi_target = 0.0;       ///< target yaw [rad]
  double k_heading = 1.0;        ///< amplitude of the eq. 24 forces [N] (seed: 1)
};

/// A scalar parameter that `--set`, parameter files and search dimensions can name (gaits/field.hpp); its
/// setter is unchecked, set_param checks the range first.
using ParamInfo = Field<GaitParams, double>;

/// All nameable parameters, in a stable order.
[[nodiscard]] const FieldTable<GaitParams, double>& param_table();
/// Throws ConfigError for an unknown name, listing the accepted ones.
[[nodiscard]] const ParamInfo& param_info(std::string_view name);
/// Sets a named parameter (after range-checking it); simplified gains G_* set whole gain vectors.
void set_param(GaitParams& p, std::string_view name, double value);
/// Reads a named parameter; for simplified gains returns the G the current vectors correspond to.
[[nodiscard]] double get_param(const GaitParams& p, std::string_view name);

/// Throws ConfigError naming the first field that is out of range, the value and the accepted range; also
/// rejects an inconsistent phi and foot targets the leg cannot reach.
void validate(const GaitParams& p);

}  // namespace gaitsweep::gaits
