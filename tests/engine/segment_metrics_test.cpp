// A gait schedule run end to end: per-segment metrics that add up to the run's, the phases settling into
// each segment's gait matrix, no jump at a switch, and the seed's walk -> trot -> bound as the speed rises.

#include "engine/segment_metrics.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "engine/cpg_control.hpp"
#include "engine/presets.hpp"
#include "engine/rollout.hpp"
#include "engine/run.hpp"
#include "engine/scenario_json.hpp"
#include "engine/schedule_json.hpp"
#include "engine/scheduler.hpp"
#include "model_support.hpp"

namespace gaitsweep::engine {
namespace {

using testing::model;

Scenario scheduled(const std::string& schedule, double duration) {
  Scenario s;
  s.duration = duration;
  apply_scenario_json(s, nlohmann::json{{"schedule", nlohmann::json::parse(schedule)}}, "test");
  return s;
}

TEST(SegmentMetrics, TheNearestGaitOfEachSeedMatrixIsItself) {
  for (gaits::Gait g : gaits::kSeedGaits) {
    const gaits::PhaseOffsets phi = gaits::phase_offsets(g);
    const auto [nearest, distance] = nearest_gait(Eigen::Vector3d(phi(0, 1), phi(0, 2), phi(0, 3)));
    EXPECT_EQ(nearest, g);
    EXPECT_NEAR(distance, 0.0, 1e-12);
  }
}

TEST(SegmentMetrics, SegmentsAddUpToTheRunAndSettleIntoTheirGaits) {
  const Scenario s = scheduled(R"({"blend": 1.0, "segments": [{"t": 0, "preset": "walk"},
      {"t": 3, "preset": "trot"}, {"t": 6, "preset": "pace"}]})",
                               9.0);
  const RunResult r = run_scenario(model(), s);
  ASSERT_EQ(r.status, RunStatus::finished);
  ASSERT_EQ(r.segments.size(), 3u);
  double dx = 0, energy = 0;
  for (const SegmentResult& seg : r.segments) {
    dx += seg.v_forward * (seg.t_end - seg.t_start);
    energy += seg.energy;
  }
  EXPECT_NEAR(dx, r.displacement_x, 1e-9);
  EXPECT_NEAR(energy, r.energy, 1e-6 * r.energy);
  EXPECT_EQ(r.segments[0].nearest_gait, "walk");
  EXPECT_EQ(r.segments[1].nearest_gait, "trot");
  EXPECT_EQ(r.segments[2].nearest_gait, "pace");
  for (const SegmentResult& seg : r.segments) EXPECT_LT(seg.phase_distance, 0.5) << seg.label;
  EXPECT_DOUBLE_EQ(r.segments[2].t_end, 9.0);
  EXPECT_EQ(r.w_fb, 0.0);  // no one gait's synchrony groups score a schedule
}

// A segment shorter than one step (blend 0 allows any gap above 0) gets no step of its own: refused, named,
// before any run. One step long is enough, and every segment then reports its own speed.
TEST(SegmentMetrics, ASegmentShorterThanAStepIsRefused) {
  const std::string two =
      R"({"blend": 0, "segments": [{"t": 0, "preset": "trot"}, {"t": 0.0005, "preset": "pace"},
      {"t": 0.5, "preset": "trot"}]})";
  try {
    validate(scheduled(two, 1.0));
    ADD_FAILURE() << "accepted a 0.5 ms segment";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("schedule.segments[0] (t = 0 s) lasts 0.0005 s, less than one step"),
              std::string::npos)
        << e.what();
  }
  Scenario last = scheduled(
      R"({"blend": 0, "segments": [{"t": 0, "preset": "trot"}, {"t": 0.9995, "preset": "pace"}]})", 1.0);
  EXPECT_THROW(validate(last), std::invalid_argument);
  const Scenario ok =
      scheduled(R"({"blend": 0, "segments": [{"t": 0, "preset": "trot"}, {"t": 0.001, "preset": "pace"},
      {"t": 0.002, "preset": "trot"}]})",
                0.5);
  validate(ok);
  const RunResult r = run_scenario(model(), ok);
  ASSERT_EQ(r.segments.size(), 3u);
  double dx = 0;
  for (const SegmentResult& seg : r.segments) {
    EXPECT_LT(std::abs(seg.v_forward), 5.0) << seg.label;  // a few m/s at most: the A1's own speeds
    dx += seg.v_forward * (seg.t_end - seg.t_start);
  }
  EXPECT_NEAR(dx, r.displacement_x, 1e-9);
}

// The largest step of any foot target, over the run, with the switch inside it.
double largest_target_step(const Scenario& s) {
  Rollout r(model(), s, make_cpg_control(s));
  r.start();
  double largest = 0;
  gaits::PerLeg<Eigen::Vector3d> last{};
  bool first = true;
  while (!r.finished()) {
    r.step();
    const gaits::ControllerOutput& out = r.controller().output();
    for (int leg = 0; leg < 4 && !first; ++leg)
      largest = std::max(largest, (out.p_desired[leg] - last[leg]).norm());
    last = out.p_desired;
    first = false;
  }
  return largest;
}

TEST(SegmentMetrics, ABlendMovesTheFootTargetsWithoutTheJumpOfAHardSwitch) {
  // h drops 6 cm at t = 1 s: switched in one step the targets jump by it; blended over 0.5 s they do not.
  const char* segments = R"("segments": [{"t": 0, "preset": "trot"}, {"t": 1, "params": {"h": 0.21}}])";
  const double hard = largest_target_step(scheduled(std::string("{\"blend\": 0, ") + segments + "}", 1.5));
  const double blended =
      largest_target_step(scheduled(std::string("{\"blend\": 0.5, ") + segments + "}", 1.5));
  const double steady = largest_target_step(scheduled(R"({"segments": [{"t": 0, "preset": "trot"}]})", 1.5));
  EXPECT_GT(hard, 0.05);
  EXPECT_LT(blended, steady * 1.2);
}

TEST(SegmentMetrics, TheWalkTrotBoundRampRunsItsGaitsWithoutFalling) {
  // The shipped speed ramp on flat ground, over replicates: each segment settles into its gait, the speed
  // rises segment by segment, and at least 80 % of the runs finish its 15 s standing.
  Scenario s;
  s.duration = 15;
  apply_scenario_json(s, nlohmann::json{{"schedule", schedule_argument("walk-trot-bound")}}, "test");
  std::vector<Scenario> runs;
  for (std::uint64_t k = 0; k < 8; ++k) {
    runs.push_back(s);
    runs.back().replicate = k;
  }
  const std::vector<RunResult> results = Scheduler(0).run_batch(model(), runs);
  int standing = 0;
  for (const RunResult& r : results) {
    standing += r.status == RunStatus::finished ? 1 : 0;
    ASSERT_EQ(r.segments.size(), 3u);
    EXPECT_EQ(r.segments[0].nearest_gait, "walk");
    EXPECT_EQ(r.segments[1].nearest_gait, "trot");
    EXPECT_EQ(r.segments[2].nearest_gait, "bound");
    EXPECT_LT(r.segments[0].v_forward, r.segments[1].v_forward);
    EXPECT_LT(r.segments[1].v_forward, r.segments[2].v_forward);
  }
  EXPECT_GE(standing, 7);  // >= 80 % of 8
}

TEST(SegmentMetrics, ASpeedRampAloneKeepsAWalkAWalkWithTegotae) {
  // Owaki et al. see a quadruped's walk turn into a trot as only the frequency rises, with Tegotae. Here,
  // with the Hopf network's coupling (w = 1) and sigma = 0.1, it does not: the phases hold the walk's
  // matrix at every frequency, while the speed rises. (docs/transitions.md has the weaker couplings.)
  const Scenario s = scheduled(R"({"blend": 2.0, "segments": [
      {"t": 0, "preset": "walk", "params": {"sigma": 0.1, "w": 1, "omega_swing": "12pi", "omega_stance": "4pi"}},
      {"t": 5, "params": {"omega_swing": "18pi", "omega_stance": "6pi"}},
      {"t": 10, "params": {"omega_swing": "36pi", "omega_stance": "12pi"}}]})",
                               15.0);
  std::vector<Scenario> runs(4, s);
  for (std::uint64_t k = 0; k < runs.size(); ++k) runs[k].replicate = k;
  for (const RunResult& r : Scheduler(0).run_batch(model(), runs)) {
    ASSERT_EQ(r.segments.size(), 3u);
    for (const SegmentResult& seg : r.segments) EXPECT_EQ(seg.nearest_gait, "walk");
    EXPECT_GT(r.segments[2].v_forward, 1.5 * r.segments[0].v_forward);
  }
}

}  // namespace
}  // namespace gaitsweep::engine
