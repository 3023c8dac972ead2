#include "rl/observation.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "gaits/leg_kinematics.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::rl {
namespace {

constexpr const char* kJointNames[3] = {"hip", "thigh", "calf"};
constexpr const char* kAxes[3] = {"x", "y", "z"};

}  // namespace

int observation_size(ObservationSpace s) {
  switch (s) {
    case ObservationSpace::joints28:
      return 28;
    case ObservationSpace::base37:
      return 37;
    case ObservationSpace::full73:
      return 73;
  }
  return 0;
}

std::vector<std::string> observation_names(ObservationSpace s) {
  std::vector<std::string> n;
  for (const char* what : {"q_", "q_dot_"})
    for (int leg = 0; leg < gaits::kNumLegs; ++leg)
      for (const char* joint : kJointNames)
        n.push_back(std::string(what) + gaits::kLegNames[leg] + "_" + joint);
  for (const char* c : {"quat_x", "quat_y", "quat_z", "quat_w"}) n.emplace_back(c);
  if (s == ObservationSpace::joints28) return n;
  for (const char* what : {"base_p_", "base_v_", "base_omega_"})
    for (const char* a : kAxes) n.push_back(std::string(what) + a);
  if (s == ObservationSpace::base37) return n;
  for (const char* what : {"foot_p_", "foot_v_", "foot_force_"})
    for (int leg = 0; leg < gaits::kNumLegs; ++leg)
      for (const char* a : kAxes) n.push_back(std::string(what) + gaits::kLegNames[leg] + "_" + a);
  return n;
}

ObservationBounds observation_bounds(ObservationSpace s) {
  const int n = observation_size(s);
  const double inf = std::numeric_limits<double>::infinity();
  ObservationBounds b{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  auto set = [&](int from, int count, double lo, double hi) {
    b.lo.segment(from, count).setConstant(lo);
    b.hi.segment(from, count).setConstant(hi);
  };
  const double centre[3] = {0.0, std::numbers::pi / 4, -std::numbers::pi / 2};
  const double half[3] = {0.2, 0.4, 0.4};
  for (int leg = 0; leg < gaits::kNumLegs; ++leg)
    for (int j = 0; j < 3; ++j) set(3 * leg + j, 1, centre[j] - half[j], centre[j] + half[j]);
  set(12, 12, -21.0, 21.0);
  set(24, 4, -1.0, 1.0);
  if (s == ObservationSpace::joints28) return b;
  set(28, 2, -inf, inf);
  set(30, 1, 0.0, 1.0);
  set(31, 3, -5.0, 5.0);
  set(34, 2, -2.0, 2.0);
  set(36, 1, -1.0, 1.0);
  if (s == ObservationSpace::base37) return b;
  set(37, 12, -0.5, 0.5);
  set(49, 12, -20.0, 20.0);
  set(61, 12, -1000.0, 1000.0);
  return b;
}

void observe(const sim::SimState& st, ObservationSpace s, Eigen::Ref<Eigen::VectorXd> out) {
  out.segment<12>(0) = st.q;
  out.segment<12>(12) = st.qd;
  out.segment<4>(24) = st.quat_world_base.coeffs();  // Eigen stores (x, y, z, w)
  if (s == ObservationSpace::joints28) return;
  out.segment<3>(28) = st.p_world_base;
  out.segment<3>(31) = st.v_world;
  out.segment<3>(34) = st.omega_base;
  if (s == ObservationSpace::base37) return;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    const gaits::LegFkJacobian fk = gaits::leg_fk_jacobian(st.q.segment<3>(3 * leg), gaits::kSideSign[leg]);
    out.segment<3>(37 + 3 * leg) = fk.p;
    out.segment<3>(49 + 3 * leg) = fk.J * st.qd.segment<3>(3 * leg);
    out.segment<3>(61 + 3 * leg) = st.R_world_base.transpose() * st.feet[leg].force_world;
  }
}

}  // namespace gaitsweep::rl
