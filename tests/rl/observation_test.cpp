#include "rl/observation.hpp"

#include <set>

#include <gtest/gtest.h>

#include "gaits/leg_kinematics.hpp"

namespace gaitsweep::rl {
namespace {

TEST(Observation, LayoutsAddUpTo28And37And73WithEveryIndexNamedOnce) {
  EXPECT_EQ(observation_size(ObservationSpace::joints28), 28);
  EXPECT_EQ(observation_size(ObservationSpace::base37), 37);
  EXPECT_EQ(observation_size(ObservationSpace::full73), 73);
  for (ObservationSpace s :
       {ObservationSpace::joints28, ObservationSpace::base37, ObservationSpace::full73}) {
    const std::vector<std::string> names = observation_names(s);
    EXPECT_EQ(static_cast<int>(names.size()), observation_size(s));
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
    const ObservationBounds b = observation_bounds(s);
    ASSERT_EQ(b.lo.size(), observation_size(s));
    EXPECT_TRUE((b.lo.array() < b.hi.array()).all());
  }
  const std::vector<std::string> n = observation_names(ObservationSpace::full73);
  EXPECT_EQ(n[0], "q_FR_hip");
  EXPECT_EQ(n[23], "q_dot_RL_calf");
  EXPECT_EQ(n[27], "quat_w");
  EXPECT_EQ(n[30], "base_p_z");
  EXPECT_EQ(n[36], "base_omega_z");
  EXPECT_EQ(n[48], "foot_p_RL_z");
  EXPECT_EQ(n[60], "foot_v_RL_z");
  EXPECT_EQ(n[72], "foot_force_RL_z");
}

// The seed's bounds: hip +-11.5 deg, thigh 45 +- 23 deg, calf 90 +- 23 deg (the framework's 0.2 and 0.4 rad),
// 21 rad/s, +-5 m/s, +-2 rad/s roll and pitch rate, +-1 rad/s yaw rate.
TEST(Observation, BoundsAreTheSeeds) {
  const ObservationBounds b = observation_bounds(ObservationSpace::full73);
  EXPECT_DOUBLE_EQ(b.hi[3], 0.2);               // FL hip
  EXPECT_NEAR(b.lo[4], 0.785398 - 0.4, 1e-6);   // FL thigh
  EXPECT_NEAR(b.hi[5], -1.570796 + 0.4, 1e-6);  // FL calf
  EXPECT_DOUBLE_EQ(b.hi[12], 21.0);
  EXPECT_TRUE(std::isinf(b.hi[28]) && std::isinf(b.lo[29]));  // base x, y unbounded
  EXPECT_DOUBLE_EQ(b.hi[31], 5.0);
  EXPECT_DOUBLE_EQ(b.hi[34], 2.0);
  EXPECT_DOUBLE_EQ(b.hi[36], 1.0);
}

// The authors' LR_BASE: the 28 joint and orientation entries, then base position, linear and angular
// velocity, index for index as the first 37 of the 73-D space, with the same bounds and values.
TEST(Observation, TheBaseSpaceIsTheFirst37OfTheFull) {
  const std::vector<std::string> base = observation_names(ObservationSpace::base37);
  const std::vector<std::string> full = observation_names(ObservationSpace::full73);
  EXPECT_EQ(base, std::vector<std::string>(full.begin(), full.begin() + 37));
  EXPECT_EQ(base.back(), "base_omega_z");
  const ObservationBounds b = observation_bounds(ObservationSpace::base37);
  const ObservationBounds f = observation_bounds(ObservationSpace::full73);
  EXPECT_TRUE(b.lo == f.lo.head(37) && b.hi == f.hi.head(37));
  sim::SimState st;
  st.q.setConstant(0.2);
  st.qd.setConstant(-1.5);
  st.p_world_base = {3.0, -0.2, 0.28};
  st.v_world = {4.5, 0.1, -0.05};
  st.omega_base = {0.4, -0.3, 0.2};
  Eigen::VectorXd o37(37), o73(73);
  observe(st, ObservationSpace::base37, o37);
  observe(st, ObservationSpace::full73, o73);
  EXPECT_EQ(o37, o73.head(37));
  EXPECT_DOUBLE_EQ(o37[28], 3.0);
  EXPECT_DOUBLE_EQ(o37[31], 4.5);
  EXPECT_DOUBLE_EQ(o37[36], 0.2);
}

TEST(Observation, ValuesSitAtTheirIndices) {
  sim::SimState st;
  for (int i = 0; i < 12; ++i) {
    st.q[i] = 0.1 * i - 0.5;
    st.qd[i] = 0.3 * i;
  }
  st.quat_world_base = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  st.R_world_base = st.quat_world_base.toRotationMatrix();
  st.p_world_base = {1.0, 2.0, 0.3};
  st.v_world = {0.5, -0.1, 0.02};
  st.omega_base = {0.01, 0.02, 0.03};
  st.feet[2].force_world = {0.0, 10.0, 30.0};
  Eigen::VectorXd o(73);
  observe(st, ObservationSpace::full73, o);
  EXPECT_DOUBLE_EQ(o[5], st.q[5]);
  EXPECT_DOUBLE_EQ(o[12 + 7], st.qd[7]);
  EXPECT_NEAR(o[26], std::sin(0.15), 1e-15);  // quaternion z
  EXPECT_NEAR(o[27], std::cos(0.15), 1e-15);  // quaternion w
  EXPECT_DOUBLE_EQ(o[29], 2.0);
  EXPECT_DOUBLE_EQ(o[32], -0.1);
  EXPECT_DOUBLE_EQ(o[36], 0.03);
  const gaits::LegFkJacobian rr = gaits::leg_fk_jacobian(st.q.segment<3>(6), -1.0);
  EXPECT_TRUE(o.segment<3>(37 + 6).isApprox(rr.p, 1e-15));
  EXPECT_TRUE(o.segment<3>(49 + 6).isApprox(rr.J * st.qd.segment<3>(6), 1e-15));
  // The force on RR in the base frame: the world force turned by -0.3 rad about z.
  const Eigen::Vector3d f = st.R_world_base.transpose() * st.feet[2].force_world;
  EXPECT_TRUE(o.segment<3>(61 + 6).isApprox(f, 1e-15));
  EXPECT_NEAR(o[61 + 6], 10.0 * std::sin(0.3), 1e-12);
}

}  // namespace
}  // namespace gaitsweep::rl
