#include "engine/metrics.hpp"

#include <gtest/gtest.h>

#include "engine/cpg_control.hpp"

namespace gaitsweep::engine {
namespace {

// A synthetic run: every leg alternates 30 steps of stance and 20 of swing (FR and RL in phase, FL and RR
// opposite, a perfect trot), the trunk moves at 0.5 m/s along x, every joint has q_dot = 1 rad/s and tau = 2
// N m.
struct Synthetic {
  Scenario scenario;
  sim::SimState state;
  gaits::ControllerOutput out;
  Synthetic() {
    scenario.params.gait = gaits::Gait::trot;
    state.qd.setConstant(1.0);
    state.tau.setConstant(2.0);
    for (int leg = 0; leg < 4; ++leg) {
      out.p_desired[leg] = Eigen::Vector3d(0.01, 0, -0.27);
      out.p_actual[leg] = Eigen::Vector3d(0, 0.002, -0.27);
    }
    out.q_desired = state.q;
    out.q_desired[1] = 0.05;
  }
  static bool a(long k) { return (k + 5) % 50 < 30; }   // FR and RL
  static bool b(long k) { return (k + 30) % 50 < 30; }  // FL and RR
  void set(long k) {
    state.t = k * scenario.dt;
    state.p_world_base = Eigen::Vector3d(0.5 * state.t, vy * state.t, z);
    state.feet[0].contact = state.feet[3].contact = a(k);
    state.feet[1].contact = state.feet[2].contact = b(k);
  }
  RunResult run(long steps) {
    set(0);
    MetricsRecorder m(scenario, CpgControl(scenario).terms(), state, 33.5);
    for (long k = 1; k <= steps; ++k) {
      set(k);
      m.record(out, state);
    }
    return m.finish(state);
  }
  double z = 0.28;
  double vy = 0.0;  ///< sideways drift [m/s]
};

TEST(Metrics, FootfallTimingFromContactRuns) {
  Synthetic s;
  const RunResult r = s.run(1000);
  ASSERT_TRUE(r.stance_time && r.swing_time && r.period_T && r.duty_ratio);
  EXPECT_NEAR(*r.stance_time, 0.030, 1e-12);
  EXPECT_NEAR(*r.swing_time, 0.020, 1e-12);
  EXPECT_NEAR(*r.period_T, 0.050, 1e-12);
  EXPECT_NEAR(*r.duty_ratio, 1.5, 1e-12);
  EXPECT_GE(r.legs[0].stance_count, 18);
}

TEST(Metrics, CostOfTransportIsEquation27) {
  Synthetic s;
  const RunResult r = s.run(1000);
  EXPECT_NEAR(r.v_base, 0.5, 1e-12);
  ASSERT_TRUE(r.cot.has_value());
  EXPECT_NEAR(*r.cot, 24.0 / (12.0 * 9.81 * 0.5), 1e-12);  // sum |q_dot tau| = 12 x 2 W
  EXPECT_NEAR(r.energy, 24.0 * 1.0, 1e-9);
  s.scenario.cot = CotConstants{12.454, 9.8};
  EXPECT_NEAR(*s.run(1000).cot, 24.0 / (12.454 * 9.8 * 0.5), 1e-12);
}

TEST(Metrics, ObjectiveIsEquation16) {
  Synthetic s;
  const RunResult r = s.run(1000);
  EXPECT_DOUBLE_EQ(r.o_fb, 2000.0);  // both diagonal pairs agree at every step
  EXPECT_DOUBLE_EQ(r.w_fb, 1e-3);
  EXPECT_NEAR(r.o_fw, 0.5, 1e-12);
  EXPECT_NEAR(r.objective, 50 * 0.5 + 50 * 0.5 + 1e-3 * 2000, 1e-9);
  s.scenario.params.gait = gaits::Gait::walk;  // eq. 17: no synchronised legs, no synchrony term
  EXPECT_NEAR(s.run(1000).objective, 50.0, 1e-9);
  s.scenario.params.gait = gaits::Gait::pace;  // pace pairs FR-RR and FL-RL agree only when a(k) == b(k)
  long agree = 0;
  for (long k = 1; k <= 1000; ++k) agree += Synthetic::a(k) == Synthetic::b(k) ? 2 : 0;
  EXPECT_DOUBLE_EQ(s.run(1000).o_fb, static_cast<double>(agree));
  EXPECT_LT(agree, 2000);
}

TEST(Metrics, TrackingErrorsAreMeanAbsolute) {
  Synthetic s;
  const RunResult r = s.run(100);
  EXPECT_NEAR(r.foot_error_L0.x(), 0.01, 1e-15);
  EXPECT_NEAR(r.foot_error_mean.y(), 0.002, 1e-15);
  EXPECT_NEAR(r.joint_error_L0[1], 0.05, 1e-15);
  EXPECT_NEAR(r.joint_error_mean[1], 0.05 / 4, 1e-15);  // only L0's thigh is off
  EXPECT_EQ(r.joint_error_L0[0], 0.0);
}

TEST(Metrics, Eq18FallZeroesTheObjective) {
  Synthetic s;
  s.z = 0.12;
  const RunResult r = s.run(100);
  EXPECT_TRUE(r.fallen_eq18);
  EXPECT_EQ(r.objective, 0.0);
  EXPECT_TRUE(r.fallen);  // z < 0.18 is the framework's rule too
  EXPECT_EQ(r.status, RunStatus::fallen);
}

// Sideways as well as forward: v_base is ||x_f - x_0|| / T (eq. 27), o_fw only the forward part (eq. 16).
TEST(Metrics, BaseVelocityCountsTheDriftButForwardDisplacementDoesNot) {
  Synthetic s;
  s.vy = 1.2;  // 0.5 forward, 1.2 sideways: 1.3 m/s in all
  const RunResult r = s.run(1000);
  EXPECT_NEAR(r.v_base, 1.3, 1e-12);
  EXPECT_NEAR(r.v_forward, 0.5, 1e-12);
  EXPECT_NEAR(r.displacement_x, 0.5, 1e-12);
  EXPECT_NEAR(r.displacement_y, 1.2, 1e-12);
  EXPECT_NEAR(r.o_bv, 1.3, 1e-12);
  EXPECT_NEAR(r.o_fw, 0.5, 1e-12);
  EXPECT_NEAR(r.objective, 50 * 1.3 + 50 * 0.5 + 1e-3 * 2000, 1e-9);
  ASSERT_TRUE(r.cot.has_value());
  EXPECT_NEAR(*r.cot, 24.0 / (12.0 * 9.81 * 1.3), 1e-12);
}

// Eq. 18's upper bound: a trunk thrown above 0.65 m is a fall for the objective, not for the framework.
TEST(Metrics, Eq18FiresAboveTheUpperBoundToo) {
  Synthetic s;
  s.z = 0.66;
  const RunResult high = s.run(100);
  EXPECT_TRUE(high.fallen_eq18);
  EXPECT_EQ(high.w_fall, 0.0);
  EXPECT_EQ(high.objective, 0.0);
  EXPECT_FALSE(high.fallen);
  EXPECT_EQ(high.status, RunStatus::finished);
  s.z = 0.64;
  const RunResult below = s.run(100);
  EXPECT_FALSE(below.fallen_eq18);
  EXPECT_GT(below.objective, 0.0);
}

TEST(Metrics, UndefinedQuantitiesAreEmpty) {
  Synthetic s;
  Scenario& sc = s.scenario;
  MetricsRecorder m(sc, CpgControl(sc).terms(), s.state, 33.5);
  const RunResult r = m.finish(s.state);  // no step at all
  EXPECT_FALSE(r.duty_ratio.has_value());
  EXPECT_FALSE(r.cot.has_value());
}

}  // namespace
}  // namespace gaitsweep::engine
