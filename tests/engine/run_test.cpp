#include "engine/run.hpp"

#include <numbers>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/cpg_control.hpp"
#include "engine/presets.hpp"
#include "engine/rollout.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "engine/scheduler.hpp"
#include "gaits/cpg_controller.hpp"
#include "gaits/leg_kinematics.hpp"
#include "model_support.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {
namespace {

using testing::model;

Scenario scenario(const std::string& preset, double duration = 10.0) {
  Scenario s;
  s.preset = preset;
  s.params = preset_params(preset);
  s.duration = duration;
  return s;
}

// Seed Tables I, III, V, VII (Cartesian PD column): v_base of the hand-modified presets.
TEST(Run, SeedPresetsWalkWithoutFallingAtTheSeedsSpeed) {
  const std::pair<const char*, double> seed_speed[] = {
      {"trot", 0.6561}, {"pace", 0.3471}, {"bound", 0.300}, {"walk", 0.4905}};
  for (auto [preset, v_seed] : seed_speed) {
    const RunResult r = run_scenario(model(), scenario(preset));
    EXPECT_EQ(r.status, RunStatus::finished) << preset;
    EXPECT_FALSE(r.fallen_eq18) << preset;
    EXPECT_GT(r.displacement_x, 0.5) << preset;
    EXPECT_GT(r.v_base, v_seed / 2) << preset;
    EXPECT_LT(r.v_base, v_seed * 2) << preset;
    ASSERT_TRUE(r.cot.has_value()) << preset;
    EXPECT_GT(*r.cot, 0.3) << preset;
    EXPECT_GT(r.objective, 0.0) << preset;
  }
}

TEST(Run, GallopWithJointAndCartesianPdDoesNotFall) {
  const Scenario s = scenario("gallop");
  ASSERT_EQ(s.params.controller, gaits::ControllerKind::both);
  const RunResult r = run_scenario(model(), s);
  EXPECT_EQ(r.status, RunStatus::finished);
  EXPECT_GT(r.displacement_x, 1.0);
}

TEST(Run, TrotMovesInTheCommandedDirection) {
  auto run_dir = [](gaits::Direction d, double a = 1, double b = 0) {
    Scenario s = scenario("trot", 5.0);
    s.params.foot.direction = d;
    s.params.foot.dir_alpha = a;
    s.params.foot.dir_beta = b;
    return run_scenario(model(), s);
  };
  const RunResult back = run_dir(gaits::Direction::backward);
  EXPECT_LT(back.displacement_x, -2.0);
  EXPECT_LT(std::abs(back.displacement_y), 1.0);
  const RunResult left = run_dir(gaits::Direction::left);
  EXPECT_GT(left.displacement_y, 2.0);
  EXPECT_LT(std::abs(left.displacement_x), 1.0);
  const RunResult right = run_dir(gaits::Direction::right);
  EXPECT_LT(right.displacement_y, -2.0);
  const RunResult diag = run_dir(gaits::Direction::diagonal, 1, 1);
  EXPECT_GT(diag.displacement_x, 1.0);
  EXPECT_GT(diag.displacement_y, 1.0);
  for (const RunResult* r : {&back, &left, &right, &diag}) EXPECT_EQ(r->status, RunStatus::finished);
}

TEST(Run, HeadingVmcReachesTheTargetYaw) {
  // The seed's unit forces (eq. 24) with psi_target = pi/8.
  Scenario s = scenario("trot", 8.0);
  s.params.heading_control = true;
  s.params.psi_target = std::numbers::pi / 8;
  const RunResult r = run_scenario(model(), s);
  ASSERT_TRUE(r.heading_settle_time.has_value());
  EXPECT_LT(*r.heading_settle_time, 5.0);
  EXPECT_LT(*r.yaw_error_final, 0.05);
  EXPECT_GT(r.vmc_fraction, 0.5);
  // Against the trot's own leftward yaw drift the unit forces are too weak; a gain k_heading = 80 turns it
  // right.
  s.params.psi_target = -std::numbers::pi / 8;
  s.params.k_heading = 80;
  const RunResult right = run_scenario(model(), s);
  ASSERT_TRUE(right.heading_settle_time.has_value());
  EXPECT_LT(*right.heading_settle_time, 5.0);
  Scenario plain = scenario("trot", 8.0);
  const RunResult free_run = run_scenario(model(), plain);
  EXPECT_GT(free_run.final_yaw, right.final_yaw + 0.3);
}

// Attitude VMC (k_att) on a trunk standing with one foot on a 4 cm box: the springs level the trunk.
TEST(Run, AttitudeVmcLevelsATiltedTrunk) {
  auto tilt = [](double k_att) {
    Scenario s = scenario("trot", 3.0);
    sim::WorldConfig wc = world_config(s);
    wc.terrain.boxes.push_back(sim::TerrainBox{Eigen::Vector3d(0.183, -0.1308, 0.02),
                                               Eigen::Vector3d(0.05, 0.05, 0.02), Eigen::Vector3d::Zero()});
    gaits::GaitParams& p = s.params;
    p = gaits::GaitParams{};
    p.foot = gaits::FootMappingParams{.d_step = 0, .h = 0.27, .g_c = 0, .g_p = 0};
    p.hopf.omega_swing = p.hopf.omega_stance = 1.0;
    p.cartesian_gains = gaits::simplified_cartesian_gains(1000, 40);
    p.k_att = k_att;
    p.r0_min = p.r0_max = 1.0;  // every oscillator on its limit cycle from the start
    Rollout r(model(), s, wc, make_cpg_control(s));
    r.start();
    while (!r.finished()) r.step();
    EXPECT_EQ(r.metrics().status, RunStatus::finished);
    return r.state().rpy.head<2>().norm();
  };
  const double without = tilt(0), with = tilt(300);
  EXPECT_GT(without, 0.08);
  EXPECT_LT(with, 0.5 * without);
}

// gaits/ FK of the simulated joint angles, placed with the simulated trunk pose, lands on the simulated feet.
TEST(Run, GaitsKinematicsAgreeWithTheSimulatedFeet) {
  Rollout r(model(), scenario("trot", 2.0), make_cpg_control(scenario("trot", 2.0)));
  r.start();
  double worst = 0;
  while (!r.finished()) {
    r.step();
    const sim::SimState& now = r.state();
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d p_leg = gaits::leg_fk(now.q.segment<3>(3 * leg), gaits::kSideSign[leg]);
      const Eigen::Vector3d p_world =
          now.p_world_base + now.R_world_base * (gaits::hip_offsets()[leg] + p_leg);
      worst = std::max(worst, (p_world - now.feet[leg].p_world).norm());
    }
  }
  EXPECT_EQ(r.steps_done(), 2000);
  EXPECT_LT(worst, 1e-3);
}

TEST(Run, SameScenarioGivesIdenticalJson) {
  Scenario s = scenario("walk", 3.0);
  s.seed = 11;
  s.terrain = TerrainKind::boxes;
  s.payload_mass = 2.0;
  const std::string a = to_json(run_scenario(model(), s)).dump();
  const std::string b = to_json(run_scenario(model(), s)).dump();
  EXPECT_EQ(a, b);
  s.seed = 12;
  EXPECT_NE(to_json(run_scenario(model(), s)).dump(), a);
}

TEST(Run, StopOnFallEndsEarlyWithZeroObjective) {
  Scenario s = scenario("pronk", 5.0);  // the hand-tuned pronk flips over in our simulation
  s.stop_on_fall = true;
  const RunResult r = run_scenario(model(), s);
  EXPECT_TRUE(r.fallen_eq18);
  EXPECT_LT(r.t_end, 5.0);
  EXPECT_EQ(r.objective, 0.0);
  EXPECT_EQ(r.w_fall, 0.0);
}

}  // namespace
}  // namespace gaitsweep::engine

namespace gaitsweep::engine {
namespace {

TEST(Run, MergedFixedLinksGiveTheSameTrot) {
  Scenario s = scenario("trot", 5.0);
  const RunResult kept = run_scenario(model(), s);
  s.merge_fixed_links = true;
  const RunResult merged = run_scenario(model(), s);
  EXPECT_NEAR(merged.v_base, kept.v_base, 0.01 * kept.v_base);
  ASSERT_TRUE(merged.duty_ratio && kept.duty_ratio);
  EXPECT_NEAR(*merged.duty_ratio, *kept.duty_ratio, 0.05 * *kept.duty_ratio);
  EXPECT_NEAR(*merged.cot, *kept.cot, 0.02 * *kept.cot);
}

}  // namespace
}  // namespace gaitsweep::engine

namespace gaitsweep::engine {
namespace {

// Tegotae feedback works with every tracker and direction and on both backends: the runs complete, each
// differs from its open-loop twin (the feedback acts), and sigma = 0 written out is the seed's run, byte for
// byte, with "sigma" absent from its JSON (so every run id of an existing search stays what it was).
TEST(Run, TegotaeWorksWithEveryTrackerDirectionAndBackend) {
  std::vector<Scenario> runs;
  for (gaits::ControllerKind c :
       {gaits::ControllerKind::joint, gaits::ControllerKind::cartesian, gaits::ControllerKind::both})
    for (gaits::Direction d : {gaits::Direction::forward, gaits::Direction::backward, gaits::Direction::left,
                               gaits::Direction::diagonal})
      for (double sigma : {0.0, 0.1}) {
        Scenario s = scenario("trot", 1.0);
        s.params.controller = c;
        s.params.foot.direction = d;
        s.params.hopf.sigma = sigma;
        runs.push_back(s);
      }
  if (sim::backend_available(sim::Backend::mujoco))
    for (double sigma : {0.0, 0.1}) {
      Scenario s = scenario("trot", 1.0);
      s.backend = sim::Backend::mujoco;
      s.params.hopf.sigma = sigma;
      runs.push_back(s);
    }
  const std::vector<RunResult> r = Scheduler(0).run_batch(model(), runs);
  for (std::size_t i = 0; i < r.size(); i += 2) {
    EXPECT_NE(r[i + 1].status, RunStatus::failed) << i << ": " << r[i + 1].failure;
    EXPECT_NE(to_json(r[i]).dump(), to_json(r[i + 1]).dump()) << i;
  }
  const Scenario trot = scenario("trot", 1.0);
  EXPECT_EQ(to_json(trot).dump().find("sigma"), std::string::npos);
  Scenario with_sigma = trot;
  with_sigma.params.hopf.sigma = 0.1;
  EXPECT_NE(to_json(with_sigma).dump().find("\"sigma\":0.1"), std::string::npos);
}

// The seed's springs alone do not calm the trot on the box field in our simulation; with the virtual damper
// of our extension the trunk pitches less. The trajectories are chaotic (a last-bit difference, as clang's
// rounding, changes a run), so the claim is a paired one over 12 terrain seeds (4 s each, before the side
// walls): the damped trunk's pitch fluctuates less on at least 10 of the 12 (a sign test: p < 0.02 if the
// damper did nothing), and by at least a quarter on average. Measured with GCC: 12 of 12, -54 %. Roll is not
// claimed: lower on 8 of 12 seeds, a paired mean difference of 0.016 +- 0.013 rad, no significant effect.
TEST(Run, DampedAttitudeVmcLowersPitchOnTheBoxFieldOverTerrainSeeds) {
  constexpr int kSeeds = 12;
  std::vector<Scenario> runs;
  for (int seed = 0; seed < kSeeds; ++seed)
    for (const auto& [k_att, d_att] : {std::pair{0.0, 0.0}, std::pair{80.0, 100.0}}) {
      Scenario s = scenario("trot", 4.0);
      s.terrain = TerrainKind::boxes;
      s.seed = static_cast<std::uint64_t>(seed);
      s.params.k_att = k_att;
      s.params.d_att = d_att;
      runs.push_back(s);
    }
  const std::vector<RunResult> r = Scheduler(0).run_batch(model(), runs);
  int lower = 0;
  double open = 0, damped = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const RunResult& a = r[2 * static_cast<std::size_t>(seed)];
    const RunResult& b = r[2 * static_cast<std::size_t>(seed) + 1];
    ASSERT_NE(a.status, RunStatus::failed) << a.failure;
    ASSERT_NE(b.status, RunStatus::failed) << b.failure;
    lower += b.pitch_std < a.pitch_std ? 1 : 0;
    open += a.pitch_std / kSeeds;
    damped += b.pitch_std / kSeeds;
  }
  EXPECT_GE(lower, 10) << "seeds where the damper lowered the pitch's fluctuation";
  EXPECT_LT(damped, 0.75 * open) << "mean pitch std: open " << open << ", damped " << damped;
}

}  // namespace
}  // namespace gaitsweep::engine
