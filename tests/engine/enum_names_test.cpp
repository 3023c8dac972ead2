#include "engine/enum_names.hpp"

#include <gtest/gtest.h>

#include "engine/records/replicate_stats.hpp"
#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "engine/scenario_fields.hpp"
#include "gaits/gait_params.hpp"
#include "rl/env_config.hpp"
#include "sim/self_collision.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {
namespace {

// Every name maps to its own enumerator and back; an unknown name is refused with the table's own list.
template <NamedEnum E>
void expect_table_serves_both_directions(std::string_view field) {
  const auto names = names_of<E>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(parse_enum<E>(field, names[i])), i) << names[i];
    EXPECT_EQ(name_of(static_cast<E>(i)), names[i]);
  }
  EXPECT_FALSE(find_enum<E>("no-such-name"));
  try {
    (void)parse_enum<E>(field, "no-such-name");
    ADD_FAILURE() << field << ": no error";
  } catch (const ConfigError& e) {
    std::string list;
    for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
    EXPECT_EQ(std::string(e.what()), std::string(field) + " = 'no-such-name' is unknown; accepted: " + list);
  }
}

TEST(EnumNames, EveryTableServesBothDirectionsAndItsErrors) {
  expect_table_serves_both_directions<gaits::Gait>("gait");
  expect_table_serves_both_directions<gaits::ControllerKind>("controller");
  expect_table_serves_both_directions<gaits::Direction>("direction");
  expect_table_serves_both_directions<gaits::Integrator>("integrator");
  expect_table_serves_both_directions<sim::Backend>("backend");
  expect_table_serves_both_directions<sim::InertiaMode>("inertia");
  expect_table_serves_both_directions<sim::PairVerdict>("verdict");
  expect_table_serves_both_directions<TerrainKind>("terrain");
  expect_table_serves_both_directions<RunStatus>("status");
  expect_table_serves_both_directions<ScoreKind>("score");
  expect_table_serves_both_directions<rl::Task>("task");
  expect_table_serves_both_directions<rl::ObservationSpace>("observation");
  expect_table_serves_both_directions<rl::ActionSpace>("action");
}

TEST(EnumNames, TablesHoldTheSpellingsJsonUses) {
  // What results logs and specs of earlier versions wrote must still parse.
  EXPECT_EQ(name_of(gaits::Gait::gallop), "gallop");
  EXPECT_EQ(name_of(gaits::ControllerKind::both), "both");
  EXPECT_EQ(name_of(sim::Backend::mujoco), "mujoco");
  EXPECT_EQ(name_of(RunStatus::fallen), "fallen");
  EXPECT_EQ(name_of(ScoreKind::cvar), "cvar");
  EXPECT_EQ(accepted_names<TerrainKind>(" | "), "flat | boxes");
}

TEST(EnumNames, ScenarioChoicesAreTheEnumTables) {
  // The accepted list of a choice field's error is the enum's table, not a list typed again.
  for (const auto& [key, names] :
       {std::pair{"backend", name_list<sim::Backend>()}, std::pair{"terrain", name_list<TerrainKind>()}}) {
    const ScenarioField* f = find_scenario_field(key);
    ASSERT_NE(f, nullptr) << key;
    ASSERT_NE(f->choices, nullptr) << key;
    EXPECT_EQ(f->choices(), names) << key;
    try {
      (void)checked_value(*f, nlohmann::json("mud"), "scenario");
      ADD_FAILURE() << key;
    } catch (const ConfigError& e) {
      std::string list;
      for (std::string_view n : names) list += (list.empty() ? "" : " | ") + std::string(n);
      EXPECT_NE(std::string(e.what()).find("accepted: " + list), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gaitsweep::engine
