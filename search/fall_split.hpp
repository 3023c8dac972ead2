#pragma once
// Ranking points whose runs a fall often ends. Where a gait falls in a third of its runs (eq. 18 scores the
// fall), whether a run fell is most of its spread: six runs of a point that falls in two of five show no
// fall one time in twenty, and among a hundred such points those lucky six rank first. Told apart, each part
// is measured where it is measured best:
//  - the fall rate, which changes slowly across the box, from the point's runs and its neighbourhood's,
//    r_p = (k_p + K_p + 1) / (n_p + N_p + 2), with K_p and N_p the other points' falls and runs weighted by a
//    Gaussian kernel (the bandwidth of kBandwidths whose neighbourhood rates predict the points' own best,
//    leave-one-out, weighted by runs; +1 and +2 Laplace's rule, as a claim weighs its falls);
//  - the score of the runs that walked, which spread far less, by empirical Bayes towards their neighbourhood
//    (search/neighbourhood_shrinkage.hpp);
//  - the score of a run a fall ended, the mean of every such run,
// and the ranking mean is m_p = (1 - r_p) w_p + r_p f. Without a run ended by a fall it is the neighbourhood
// mean of all runs.

#include <vector>

#include "search/neighbourhood_shrinkage.hpp"

namespace gaitsweep::search {

/// A point's runs told apart by whether a fall ended them (engine::replicate_ended_by_fall).
struct SplitRuns {
  PointSummary walked;    ///< the runs no fall ended
  std::size_t ended = 0;  ///< the runs a fall ended
  double ended_sum = 0;   ///< their objectives, summed
};

/// A point's coordinates scaled to [0, 1] per dimension, and its runs told apart.
struct PlacedSplit {
  std::vector<double> x;
  SplitRuns runs;
};

struct FallSplitMeans {
  std::vector<double> means;    ///< m_p, in the input's order
  std::vector<double> rates;    ///< r_p (empty without a run ended by a fall)
  double rate_bandwidth = 0;    ///< the rates' (infinity: one rate for all)
  double walked_bandwidth = 0;  ///< the walked runs' (neighbourhood_means)
};

[[nodiscard]] FallSplitMeans fall_split_means(const std::vector<PlacedSplit>& points);

}  // namespace gaitsweep::search
