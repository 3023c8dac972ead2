#include "reports/convergence_plot.hpp"

namespace gaitsweep::reports {

Figure convergence_figure(const std::vector<std::pair<std::string, Curve>>& curves, double true_best) {
  const Color colors[] = {Color::blue, Color::orange, Color::green, Color::red, Color::purple, Color::brown};
  Figure f;
  f.title = "Search strategies on the benchmark space";
  f.width = 1000;
  f.height = 600;
  Panel p{"True score of the reported point against the simulated time spent",
          "simulated seconds [s]",
          "true score (mean objective over 16 replicates)",
          {},
          {},
          {},
          {},
          {}};
  double x_max = 1;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    Series s{curves[i].first, {}, {}, colors[i % 6], i >= 6, false};
    for (const auto& [x, y] : curves[i].second) {
      s.x.push_back(x);
      s.y.push_back(y);
      x_max = std::max(x_max, x);
    }
    p.series.push_back(s);
  }
  p.series.push_back(Series{"true best", {0, x_max}, {true_best, true_best}, Color::black, true, false});
  f.panels.push_back(p);
  return f;
}

}  // namespace gaitsweep::reports
