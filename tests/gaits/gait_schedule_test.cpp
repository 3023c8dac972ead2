// Gait transitions: the blend between two parameter sets and the schedule that sequences them.

#include "gaits/gait_schedule.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaits/config_error.hpp"
#include "gaits/gait.hpp"

namespace gaitsweep::gaits {
namespace {

GaitParams gait_params(Gait g, double omega_swing, double h) {
  GaitParams p;
  p.gait = g;
  p.phi = phase_offsets(g);
  p.hopf.omega_swing = omega_swing;
  p.hopf.omega_stance = omega_swing / 3;
  p.foot.h = h;
  return p;
}

GaitSchedule walk_trot_bound(double blend) {
  GaitSchedule s;
  s.blend = blend;
  s.segments = {{0.0, "walk", gait_params(Gait::walk, 18 * std::numbers::pi, 0.27), {}},
                {4.0, "trot", gait_params(Gait::trot, 16 * std::numbers::pi, 0.25), {}},
                {8.0, "bound", gait_params(Gait::bound, 24 * std::numbers::pi, 0.24), {}}};
  return s;
}

TEST(GaitSchedule, TheBlendStartsAtOneSetEndsAtTheOtherAndKeepsPhiConsistent) {
  for (Gait from : kSeedGaits)
    for (Gait to : kSeedGaits) {
      const GaitParams a = gait_params(from, 10, 0.27), b = gait_params(to, 30, 0.22);
      EXPECT_EQ(blend_params(a, b, 0.0).phi, a.phi);
      EXPECT_EQ(blend_params(a, b, 1.0).phi, b.phi);
      for (double s = 0.05; s < 1.0; s += 0.1) {
        const GaitParams p = blend_params(a, b, s);
        EXPECT_NO_THROW(validate_phase_offsets(p.phi)) << "at s = " << s;
        EXPECT_NEAR(p.hopf.omega_swing, 10 + 20 * s, 1e-12);
        EXPECT_NEAR(p.foot.h, 0.27 - 0.05 * s, 1e-12);
        EXPECT_EQ(p.gait, s < 0.5 ? from : to);  // the label switches at the midpoint
      }
    }
}

TEST(GaitSchedule, EachLegsOffsetTakesTheShorterArc) {
  // walk -> trot: RR's offset behind FR goes from 3π/2 to π, a quarter turn, not three quarters.
  const GaitParams walk = gait_params(Gait::walk, 10, 0.27), trot = gait_params(Gait::trot, 10, 0.27);
  const double start = walk.phi(0, 2), end = trot.phi(0, 2);
  const double half = wrap_2pi(blend_params(walk, trot, 0.5).phi(0, 2));
  EXPECT_NEAR(std::abs(wrap_pi(half - start)), std::abs(wrap_pi(end - start)) / 2, 1e-12);
  EXPECT_LE(std::abs(wrap_pi(end - start)), std::numbers::pi + 1e-12);
}

TEST(GaitSchedule, ParametersMoveWithoutAJumpAndSettleOnEachSegment) {
  const GaitSchedule s = walk_trot_bound(1.0);
  const double dt = 0.001;
  double max_step = 0;
  GaitParams before = params_at(s, 0.0);
  for (double t = dt; t < 12.0; t += dt) {
    const GaitParams now = params_at(s, t);
    max_step = std::max(max_step, std::abs(now.hopf.omega_swing - before.hopf.omega_swing));
    before = now;
  }
  // The largest change, 8π rad/s over a 1 s smoothstep, is at most 1.5 x 8π dt per step.
  EXPECT_LE(max_step, 1.5 * 8 * std::numbers::pi * dt + 1e-12);
  EXPECT_GT(max_step, 8 * std::numbers::pi * dt);  // ... and it did move
  EXPECT_EQ(params_at(s, 6.0).phi, phase_offsets(Gait::trot));
  EXPECT_EQ(params_at(s, 11.0).phi, phase_offsets(Gait::bound));
  EXPECT_EQ(segment_at(s, 3.999), 0);
  EXPECT_EQ(segment_at(s, 4.0), 1);
  EXPECT_TRUE(blending_at(s, 4.5));
  EXPECT_FALSE(blending_at(s, 5.0));
  // With no blend the switch is one step.
  const GaitSchedule hard = walk_trot_bound(0.0);
  EXPECT_EQ(params_at(hard, 3.9999).phi, phase_offsets(Gait::walk));
  EXPECT_EQ(params_at(hard, 4.0).phi, phase_offsets(Gait::trot));
}

std::string error_of(const GaitSchedule& s) {
  try {
    validate(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitSchedule, BadSchedulesAreRefusedNamingTheSegment) {
  EXPECT_EQ(error_of(walk_trot_bound(1.0)), "");
  GaitSchedule late = walk_trot_bound(1.0);
  late.segments[0].t_start = 0.5;
  EXPECT_NE(error_of(late).find("schedule.segments[0].t"), std::string::npos);
  GaitSchedule close = walk_trot_bound(1.0);
  close.segments[2].t_start = 4.5;
  EXPECT_NE(error_of(close).find("schedule.segments[2].t = 4.5 s is 0.5 s after"), std::string::npos);
  GaitSchedule tracker = walk_trot_bound(1.0);
  tracker.segments[1].params.controller = ControllerKind::joint;
  EXPECT_NE(error_of(tracker).find("schedule.segments[1] (trot) uses another tracker"), std::string::npos);
  GaitSchedule bad = walk_trot_bound(1.0);
  bad.segments[2].params.foot.h = 5.0;
  EXPECT_NE(error_of(bad).find("schedule.segments[2] (bound): h = 5"), std::string::npos);
  EXPECT_NE(error_of(GaitSchedule{}).find("schedule.segments is empty"), std::string::npos);
  GaitSchedule negative = walk_trot_bound(-1.0);
  EXPECT_NE(error_of(negative).find("schedule.blend = -1"), std::string::npos);
}

}  // namespace
}  // namespace gaitsweep::gaits
