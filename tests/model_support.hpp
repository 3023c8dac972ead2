#pragma once
// The shipped A1 model for the tests that simulate: loaded once per test process.

#include "sim/a1_model.hpp"

namespace gaitsweep::testing {

inline const sim::A1Model& model() {
  static const sim::A1Model m = sim::default_a1_model();
  return m;
}

}  // namespace gaitsweep::testing
