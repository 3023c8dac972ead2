#pragma once
// Pareto dominance on objective vectors, all minimised (a maximised objective enters negated), with Deb's
// constrained domination: NSGA-II's non-dominated sorting and crowding distance (Deb, Pratap, Agarwal and
// Meyarivan, IEEE TEC 2002), and the hypervolume a front dominates up to a reference point.

#include <cstddef>
#include <vector>

namespace gaitsweep::search {

/// A point as the front sees it: objective values (minimised) and its constraint violation (0: feasible).
struct Evaluation {
  std::vector<double> f;
  double violation = 0.0;
};

/// a dominates b: no worse in every objective and better in one.
[[nodiscard]] bool dominates(const std::vector<double>& a, const std::vector<double>& b);
/// Deb's rule: a feasible point beats an infeasible one; of two infeasible ones the smaller violation wins;
/// of two feasible ones, Pareto dominance.
[[nodiscard]] bool constrained_dominates(const Evaluation& a, const Evaluation& b);

/// The points' indices sorted into fronts by constrained domination: front 0 is dominated by none, front k
/// by points of fronts < k only. Within a front, indices ascend.
[[nodiscard]] std::vector<std::vector<std::size_t>> non_dominated_fronts(
    const std::vector<Evaluation>& points);

/// The crowding distance of each point of `front` (in its order): per objective, the gap between its two
/// neighbours over the objective's span, summed; the extremes of each objective get infinity.
[[nodiscard]] std::vector<double> crowding_distances(const std::vector<Evaluation>& points,
                                                     const std::vector<std::size_t>& front);

/// The volume of objective space the points dominate and the reference point bounds (all minimised); points
/// not better than the reference in every objective add nothing. Exact, by slicing the last objective.
[[nodiscard]] double hypervolume(std::vector<std::vector<double>> points,
                                 const std::vector<double>& reference);

}  // namespace gaitsweep::search
