#pragma once
// The shipped model's self-collision analyses (sim/self_collision.hpp), made when gaitsweep was built: the
// build runs sim/self_collision_table.cpp on sim/models/a1.urdf and compiles what it writes, so no process
// spends the ~0.15 s the analyses take. Internal to sim/ (sim/load_model.cpp).

#include "sim/self_collision.hpp"

namespace gaitsweep::sim::detail {

/// The analyses of the embedded model's layout and of its merged one, with their geometry keys.
[[nodiscard]] SelfCollisionAnalyses::ByGeometry embedded_self_collision_analyses();

}  // namespace gaitsweep::sim::detail
