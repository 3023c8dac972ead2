// Fuzz target: a robot model (gaitsweep run --model FILE): URDF text through our value checks and urdfdom
// into an A1Model in every inertia mode. A model it accepts has finite, non-negative masses and finite
// inertias and frames.

#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "sim/a1_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitsweep;
  for (const sim::InertiaMode mode :
       {sim::InertiaMode::pybullet, sim::InertiaMode::urdf, sim::InertiaMode::aabb})
    fuzz::expect_clean_refusal([&] {
      const sim::A1Model m = sim::parse_a1_model(fuzz::as_text(data, size), mode);
      for (const sim::ModelLink& l : m.links) {
        if (!(std::isfinite(l.mass) && l.mass >= 0))
          fuzz::fail("an accepted model has a bad mass: " + l.name);
        if (!l.I_com.allFinite() || !l.p_link_com.allFinite() || !l.X_parent_joint.matrix().allFinite())
          fuzz::fail("an accepted model has a non-finite inertia or frame: " + l.name);
      }
    });
  return 0;
}
