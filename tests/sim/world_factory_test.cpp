// The world factory: backend names both ways, unknown ones named; a snapshot of another backend refused.

#include "sim/world_factory.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "engine/enum_names.hpp"
#include "model_support.hpp"
#include "sim/model_error.hpp"
#include "sim/physics_world.hpp"

namespace gaitsweep::sim {
namespace {

using testing::model;

TEST(WorldFactory, ASnapshotOfAnotherBackendIsRefused) {
  if (!backend_available(Backend::mujoco)) GTEST_SKIP() << "mujoco is not built in";
  const std::unique_ptr<PhysicsWorld> b = make_world(Backend::bullet, model(), {});
  const std::unique_ptr<PhysicsWorld> m = make_world(Backend::mujoco, model(), {});
  EXPECT_THROW(b->restore(*m->snapshot()), ModelError);
  EXPECT_THROW(m->restore(*b->snapshot()), ModelError);
}

TEST(WorldFactory, BackendNamesRoundTripAndUnknownOnesAreNamed) {
  for (std::string_view n : engine::names_of<Backend>())
    EXPECT_EQ(engine::name_of(engine::parse_enum<Backend>("backend", n)), n);
  try {
    (void)engine::parse_enum<Backend>("backend", "ode");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ode'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bullet, mujoco"), std::string::npos);
  }
}

}  // namespace
}  // namespace gaitsweep::sim
