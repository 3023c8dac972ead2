#pragma once
// A per-step CSV trace of a run: everything the seed's Figures 7-11 and 26-28 plot, and what a 3D replay
// needs (base pose, joint angles, contacts, world foot positions). Only written when asked.

#include <ostream>
#include <string>
#include <vector>

#include "engine/controller.hpp"
#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

/// Appends ",value" to a CSV row, the shortest text that reads back to the same double.
void append_csv_value(std::string& row, double v);

class TraceWriter {
 public:
  /// Every `every`-th step is a row.
  TraceWriter(std::ostream& out, int every = 1);

  /// Writes the header: "t", the controller's own columns, then the columns every run has.
  void begin(const Controller& controller);
  /// One step: the controller's columns, the output that acted and the state after it.
  void record(long step, const Controller& controller, const gaits::ControllerOutput& out,
              const sim::SimState& state);

  /// The columns every run has, in order (after "t" and the controller's).
  [[nodiscard]] static const std::vector<std::string>& common_columns();

 private:
  std::ostream& out_;
  int every_;
  std::string line_;
};

}  // namespace gaitsweep::engine
