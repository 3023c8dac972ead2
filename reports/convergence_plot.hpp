#pragma once
// The search benchmark's convergence plot: per strategy, the true score of the point it would report against
// the simulated seconds it has spent.

#include <string>
#include <utility>
#include <vector>

#include "reports/figure.hpp"

namespace gaitsweep::reports {

using Curve = std::vector<std::pair<double, double>>;  ///< (simulated seconds, true score)

[[nodiscard]] Figure convergence_figure(const std::vector<std::pair<std::string, Curve>>& curves,
                                        double true_best);

}  // namespace gaitsweep::reports
