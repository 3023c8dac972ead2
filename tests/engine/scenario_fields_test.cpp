#include "engine/scenario_fields.hpp"

#include <set>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::engine {
namespace {

std::string scenario_error_of(const nlohmann::json& j) {
  try {
    Scenario s;
    apply_scenario_json(s, j, "test");
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioFields, EveryFieldRoundTripsThroughJson) {
  Scenario s;
  s.preset = "pace";
  s.params = preset_params("pace");
  s.terrain = TerrainKind::boxes;
  s.payload_mass = 2.5;
  s.ground_friction = 0.7;
  s.solver_iterations = 77;
  s.duration = 3.25;
  s.dt = 0.002;
  s.seed = 18446744073709551615ull;
  s.stop_on_fall = true;
  s.merge_fixed_links = true;
  s.objective = {1, 2, 3};
  s.cot = {11, 9.7};
  s.backend = sim::Backend::mujoco;
  s.replicate = 3;
  Scenario back;
  apply_scenario_json(back, to_json(s), "test");
  EXPECT_EQ(to_json(back), to_json(s));
  for (const ScenarioField& f : scenario_fields()) EXPECT_EQ(f.get(back), f.get(s)) << f.key;
  EXPECT_TRUE(gaits::equal_fields(scenario_fields(), back, s));
  EXPECT_FALSE(gaits::equal_fields(scenario_fields(), Scenario{}, s));
  EXPECT_EQ(to_json(s)["backend"], "mujoco");
  EXPECT_EQ(to_json(s)["objective"]["w_fb"], 3.0);
}

TEST(ScenarioFields, NewFieldsAtTheirDefaultStayOutOfTheJsonSoOldRunIdsHold) {
  const nlohmann::json j = to_json(Scenario{});
  EXPECT_FALSE(j.contains("backend"));
  for (const ScenarioField& f : scenario_fields())
    if (!f.written) {
      const std::string name(f.key);
      const std::size_t dot = name.find('.');
      EXPECT_TRUE(dot == std::string::npos ? j.contains(name)
                                           : j[name.substr(0, dot)].contains(name.substr(dot + 1)))
          << name;
    }
}

// A whole number written as a float (1e3, 1000.0) is that number; a fraction is not, nor a float too large to
// be exact, and a seed past 2^64 - 1 is out of range rather than "not a whole number".
TEST(ScenarioFields, AWholeNumberWrittenAsAFloatIsThatNumber) {
  Scenario s;
  apply_scenario_json(s, {{"iterations", 1e3}, {"seed", 1e3}}, "test");
  EXPECT_EQ(s.solver_iterations, 1000);
  EXPECT_EQ(s.seed, 1000u);
  EXPECT_EQ(to_json(s)["iterations"], 1000);  // written back as the integer it is
  EXPECT_NE(scenario_error_of({{"iterations", 1000.5}}).find("iterations = 1000.5 is not a whole number"),
            std::string::npos);
  EXPECT_NE(scenario_error_of({{"iterations", 1e5}}).find("is out of range"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"seed", 18446744073709551616.0}})
                .find("is out of range; accepted: a whole number from 0"),
            std::string::npos);
  EXPECT_NE(scenario_error_of({{"seed", 1e17}}).find("is not exact as a float"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"seed", -3.0}}).find("is not a non-negative whole number"),
            std::string::npos);
}

// A schedule time past the run's end is named in a person's digits, not 300 of them.
TEST(ScenarioFields, ATimePastTheRunsEndIsNamedShortly) {
  const std::string e = scenario_error_of(
      {{"duration", 1.0},
       {"schedule", {{"segments", {{{"t", 0}, {"preset", "trot"}}, {{"t", 1e300}, {"preset", "walk"}}}}}}});
  EXPECT_NE(e.find("schedule.segments[1].t = 1e+300 s is not before the run's end (duration = 1 s)"),
            std::string::npos)
      << e;
  EXPECT_LT(e.size(), 200u) << e;
}

TEST(ScenarioFields, ErrorsNameTheFieldTheValueAndWhatIsAccepted) {
  EXPECT_NE(scenario_error_of({{"payload", 21}}).find("payload = 21"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"payload", 21}}).find("20"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"iterations", 4294967297}}).find("iterations = 4294967297 is out of range"),
            std::string::npos);
  EXPECT_NE(scenario_error_of({{"iterations", 2.5}}).find("not a whole number"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"seed", -1}}).find("seed = -1"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"backend", "ode"}}).find("bullet | mujoco"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"terrain", "mud"}}).find("flat | boxes"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"stop_on_fall", 1}}).find("true | false"), std::string::npos);
  EXPECT_NE(scenario_error_of({{"objective", {{"w_xx", 1}}}})
                .find("objective.w_xx is unknown; accepted: w_bv, w_fw, w_fb"),
            std::string::npos);
  EXPECT_NE(scenario_error_of({{"duration", "1e400pi"}}).find("duration"), std::string::npos);
  const std::string unknown = scenario_error_of({{"wobble", 1}});
  EXPECT_NE(unknown.find("wobble"), std::string::npos);
  EXPECT_NE(unknown.find(accepted_scenario_keys()), std::string::npos);
  EXPECT_EQ(scenario_error_of({{"payload", 8}, {"duration", "pi"}}), "");  // within range, a multiple of pi
}

TEST(ScenarioFields, TheAcceptedKeysListEveryTopLevelKeyOnce) {
  const std::string keys = accepted_scenario_keys();
  EXPECT_EQ(keys,
            "preset, schedule, backend, terrain, payload, friction, box_height, push, iterations, duration, "
            "checkpoints, dt, seed, "
            "replicate, stop_on_fall, "
            "merge_fixed_links, objective, cot, params");
  std::set<std::string_view> names;
  for (const ScenarioField& f : scenario_fields()) EXPECT_TRUE(names.insert(f.key).second) << f.key;
}

TEST(ScenarioFields, CommandLineWordsBecomeTheFieldsJsonType) {
  EXPECT_EQ(value_from_text(*find_scenario_field("seed"), "-1"), nlohmann::json(-1));
  EXPECT_EQ(value_from_text(*find_scenario_field("duration"), "16pi"), nlohmann::json("16pi"));
  EXPECT_EQ(value_from_text(*find_scenario_field("backend"), "mujoco"), nlohmann::json("mujoco"));
  EXPECT_THROW((void)checked_value(*find_scenario_field("seed"), nlohmann::json(-1), "--seed"),
               std::invalid_argument);
  EXPECT_DOUBLE_EQ(checked_value(*find_scenario_field("duration"), "2pi", "--duration").get<double>(),
                   2 * 3.141592653589793);
}

}  // namespace
}  // namespace gaitsweep::engine
