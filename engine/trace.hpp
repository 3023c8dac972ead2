#pragma once
// A per-step CSV trace of a run: everything the seed's Figures 7-11 and 26-28 plot, and what a 3D replay
// needs (base pose, joint angles, contacts, world foot positions). Only written when asked.

#include <ostream>
#include <string>

#include "gaits/cpg_controller.hpp"
#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

class TraceWriter {
 public:
  /// Writes the header at once; then every `every`-th step is a row.
  TraceWriter(std::ostream& out, int every = 1);

  /// The controller's CPG state and the output that acted (the controller's own, or a policy's).
  void record(long step, const gaits::CpgController& controller, const gaits::ControllerOutput& out,
              const sim::SimState& state);

  /// The column names, in order.
  [[nodiscard]] static const std::vector<std::string>& columns();

 private:
  std::ostream& out_;
  int every_;
  std::string line_;
};

}  // namespace gaitsweep::engine
