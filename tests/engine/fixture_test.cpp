// The architecture step must not change what a user sees: `gaitsweep run` outputs recorded with version
// 0.1.0 (tests/fixtures/v0.1/, written before the rollout, the typed records and the field table existed)
// are reproduced field by field, with 0.1's inertia rule (--inertia aabb). New fields are allowed; no old
// field may change.

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::engine {
namespace {

nlohmann::json fixture(const std::string& name) {
  std::ifstream in(std::string(GAITSWEEP_SOURCE_DIR) + "/tests/fixtures/v0.1/" + name);
  EXPECT_TRUE(in) << name;
  return nlohmann::json::parse(in);
}

// Every key of `old` is in `now` with the same value (recursively), compared exactly.
void expect_superset(const nlohmann::json& old, const nlohmann::json& now, const std::string& at) {
  if (old.is_object()) {
    ASSERT_TRUE(now.is_object()) << at;
    for (const auto& [k, v] : old.items()) {
      ASSERT_TRUE(now.contains(k)) << at << "." << k << " is gone";
      expect_superset(v, now[k], at + "." + k);
    }
  } else {
    EXPECT_EQ(old, now) << at;
  }
}

void reproduce(const std::string& name) {
  const nlohmann::json old = fixture(name);
  Scenario s;
  apply_scenario_json(s, old["scenario"], name);
  expect_superset(old["scenario"], to_json(s), "scenario");
  // 0.1 gave every link the AABB-box inertia; PyBullet's exact rule (the default since 0.2) moves the feet.
  const sim::A1Model model = sim::default_a1_model(sim::InertiaMode::aabb);
  expect_superset(old["result"], to_json(run_scenario(model, s)), "result");
}

TEST(Version01Fixtures, TheTrotRunIsUnchanged) {
  reproduce("run_trot.json");
}

TEST(Version01Fixtures, APaceOnTheBoxFieldWithAPayloadIsUnchanged) {
  reproduce("run_pace_boxes_payload.json");
}

}  // namespace
}  // namespace gaitsweep::engine
