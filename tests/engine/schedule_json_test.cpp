// Gait schedules as JSON: both forms, the segments a speed command makes, what a scenario writes back.

#include "engine/schedule_json.hpp"

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/scenario.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::engine {
namespace {

using nlohmann::json;

std::string schedule_error_of(const json& j) {
  try {
    (void)schedule_from_json(j, preset_params("trot"), "schedule");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScheduleJson, ASpeedCommandStartsASegmentWhereItEntersEachBand) {
  const json j = json::parse(R"({"blend": 1.0, "speed": [{"t": 0, "v": 0.3}, {"t": 15, "v": 1.0}],
      "gaits": [{"preset": "walk", "up_to": 0.6}, {"preset": "trot", "up_to": 0.85}, {"preset": "bound/fast"}]})");
  const gaits::GaitSchedule s = schedule_from_json(j, preset_params("trot"), "schedule");
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[0].label, "walk");
  EXPECT_EQ(s.segments[1].label, "trot");
  EXPECT_EQ(s.segments[2].label, "bound/fast");
  EXPECT_DOUBLE_EQ(s.segments[0].t_start, 0.0);
  EXPECT_NEAR(s.segments[1].t_start, (0.6 - 0.3) / 0.7 * 15, 1e-12);
  EXPECT_NEAR(s.segments[2].t_start, (0.85 - 0.3) / 0.7 * 15, 1e-12);
  EXPECT_DOUBLE_EQ(*s.segments[1].v_command, 0.6);
  EXPECT_EQ(s.segments[2].params.phi, preset_params("bound/fast").phi);
  EXPECT_EQ(s.segments[2].params.hopf.omega_swing, preset_params("bound/fast").hopf.omega_swing);
  // Down again: a command that rises and falls re-enters the bands in reverse.
  const json back = json::parse(R"({"speed": [{"t": 0, "v": 0.3}, {"t": 5, "v": 0.7}, {"t": 10, "v": 0.3}],
      "gaits": [{"preset": "walk", "up_to": 0.5}, {"preset": "trot"}]})");
  const gaits::GaitSchedule b = schedule_from_json(back, preset_params("trot"), "schedule");
  ASSERT_EQ(b.segments.size(), 3u);
  EXPECT_EQ(b.segments[2].label, "walk");
  EXPECT_NEAR(b.segments[2].t_start, 5 + 0.2 / 0.4 * 5, 1e-12);
}

TEST(ScheduleJson, ASegmentWithoutAPresetContinuesFromTheOneBefore) {
  const json j =
      json::parse(R"({"blend": 2, "segments": [{"t": 0, "preset": "walk", "params": {"sigma": 0.1}},
      {"t": 5, "params": {"omega_swing": "36pi"}}]})");
  const gaits::GaitSchedule s = schedule_from_json(j, preset_params("trot"), "schedule");
  EXPECT_EQ(s.blend, 2.0);
  EXPECT_EQ(s.segments[1].label, "walk");
  EXPECT_EQ(s.segments[1].params.hopf.sigma, 0.1);
  EXPECT_EQ(s.segments[1].params.phi, preset_params("walk").phi);
  EXPECT_NEAR(s.segments[1].params.hopf.omega_swing, 36 * 3.141592653589793, 1e-9);
  EXPECT_EQ(s.segments[1].params.hopf.omega_stance, preset_params("walk").hopf.omega_stance);
}

TEST(ScheduleJson, WhatAScenarioWritesReadsBackToTheSameScenario) {
  Scenario s;
  s.duration = 15;
  apply_scenario_json(s, json{{"schedule", json::parse(R"({"blend": 1.0, "speed": [{"t": 0, "v": 0.3},
      {"t": 15, "v": 1.0}], "gaits": [{"preset": "walk", "up_to": 0.6}, {"preset": "trot", "params":
      {"sigma": 0.2}, "up_to": 0.85}, {"preset": "bound/fast"}]})")}},
                      "test");
  ASSERT_EQ(s.schedule.segments.size(), 3u);
  EXPECT_EQ(s.params.phi, preset_params("walk").phi);  // the scenario's parameters are its first segment's
  const json written = to_json(s);
  Scenario again;
  apply_scenario_json(again, written, "again");
  EXPECT_EQ(to_json(again), written);
  EXPECT_EQ(again.schedule.segments[1].params.hopf.sigma, 0.2);
  EXPECT_EQ(*again.schedule.segments[2].v_command, 0.85);
  // No schedule: no key, so every earlier run id stays what it was.
  EXPECT_FALSE(to_json(Scenario{}).contains("schedule"));
}

TEST(ScheduleJson, BadSchedulesNameTheKeyAndWhatIsAccepted) {
  EXPECT_NE(schedule_error_of(json::parse(R"({"segments": [{"t": 0}], "speed": []})")).find("not both"),
            std::string::npos);
  EXPECT_NE(schedule_error_of(json::parse(R"({"blend": 1})")).find("needs \"segments\" or \"speed\""),
            std::string::npos);
  EXPECT_NE(schedule_error_of(json::parse(R"({"segments": [{"t": 0, "gait": "trot"}]})"))
                .find("schedule.segments[0].gait is unknown; accepted: t, preset, params, label, v_command"),
            std::string::npos);
  EXPECT_NE(
      schedule_error_of(json::parse(R"({"segments": [{"t": 0, "preset": "amble"}]})")).find("preset 'amble'"),
      std::string::npos);
  EXPECT_NE(schedule_error_of(json::parse(R"({"segments": [{"preset": "walk"}]})"))
                .find("schedule.segments[0].t is missing"),
            std::string::npos);
  EXPECT_NE(schedule_error_of(json::parse(R"({"speed": [{"t": 0, "v": 0.3}], "gaits": [{"preset": "walk"},
      {"preset": "trot"}]})"))
                .find("schedule.gaits[0].up_to is missing"),
            std::string::npos);
  EXPECT_NE(
      schedule_error_of(json::parse(R"({"speed": [{"t": 1, "v": 0.3}], "gaits": [{"preset": "walk"}]})"))
          .find("schedule.speed[0].t must be 0"),
      std::string::npos);
  EXPECT_NE(
      schedule_error_of(json::parse(R"({"segments": [{"t": 0, "preset": "walk", "params": {"w": -3}}]})"))
          .find("w = -3"),
      std::string::npos);
}

// A speed command's segments are the schedule's, not the user's: its errors name the switch the user can find
// in what they wrote (the gait, the time and the speed), never a "schedule.segments[1]" they never wrote.
TEST(ScheduleJson, ASpeedCommandsErrorsNameItsSwitchesNotSegmentsNeverWritten) {
  auto error_after_parse = [](const char* text, double duration) {
    Scenario s;
    s.params = preset_params("trot");
    s.duration = duration;
    try {
      s.schedule = schedule_from_json(json::parse(text), s.params, "schedule");
      s.params = s.schedule.segments[0].params;
      validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Walk to 0.6 m/s, reached 3/7 s into a ramp of 1 s: sooner than the 3 s blend.
  const std::string fast =
      error_after_parse(R"({"blend": 3.0, "speed": [{"t": 0, "v": 0.3}, {"t": 1, "v": 1.0}],
      "gaits": [{"preset": "walk", "up_to": 0.6}, {"preset": "trot"}]})",
                        10.0);
  EXPECT_NE(fast.find("the speed command's switch to trot at t = 0.428571 s (v = 0.6 m/s) comes 0.428571 s "
                      "after the switch before; expected at least the blend, 3 s"),
            std::string::npos)
      << fast;
  // The ramp's bound switch comes after a 2 s run's end.
  const std::string late =
      error_after_parse(R"({"blend": 1.0, "speed": [{"t": 0, "v": 0.3}, {"t": 15, "v": 1.0}],
      "gaits": [{"preset": "walk", "up_to": 0.6}, {"preset": "trot", "up_to": 0.85}, {"preset": "bound/fast"}]})",
                        2.0);
  EXPECT_NE(
      late.find("the speed command's switch to bound/fast at t = 11.7857 s (v = 0.85 m/s) is not before "
                "the run's end (duration = 2 s)"),
      std::string::npos)
      << late;
  // Walk's band left within a step.
  const std::string brief =
      error_after_parse(R"({"blend": 0.0, "speed": [{"t": 0, "v": 0.3}, {"t": 0.0001, "v": 1.0}],
      "gaits": [{"preset": "walk", "up_to": 0.6}, {"preset": "trot"}]})",
                        10.0);
  EXPECT_NE(brief.find("the speed command's first gait, walk (v = 0.3 m/s) lasts"), std::string::npos)
      << brief;
  for (const std::string& e : {fast, late, brief}) EXPECT_EQ(e.find("segments["), std::string::npos) << e;
}

TEST(ScheduleJson, ShippedSchedulesAreFoundByNameAndOthersAreNamed) {
  const std::vector<std::string> names = schedule_names();
  ASSERT_FALSE(names.empty());
  EXPECT_NE(std::find(names.begin(), names.end(), "walk-trot-bound"), names.end());
  for (const std::string& n : names) {
    Scenario s;
    s.duration = 15;
    EXPECT_NO_THROW(apply_scenario_json(s, json{{"schedule", schedule_argument(n)}}, n)) << n;
  }
  try {
    (void)schedule_argument("no-such-schedule");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shipped: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("walk-trot-bound"), std::string::npos);
  }
}

}  // namespace
}  // namespace gaitsweep::engine
