#pragma once
// A figure as data: panels of labelled series. Building a figure (from a trace, from a search) is pure and
// testable; render() draws it with PLplot into PNG and SVG.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitsweep::reports {

enum class Color { blue, orange, green, red, purple, brown, grey, black };

struct Series {
  std::string label;
  std::vector<double> x, y;
  Color color = Color::blue;
  bool dashed = false;
  bool points = false;            ///< mark the points as well as joining them
  std::string marker = "#(728)";  ///< what marks them: PLplot text ("#(728)" a star, "o" a ring)
  bool line = true;               ///< join the points (false: a cloud of marks, with points set)
};

/// Horizontal bars [x0, x1) on row `row` (a footfall diagram's stance phases).
struct Bars {
  std::string label;
  int row = 0;
  std::vector<std::pair<double, double>> spans;
  Color color = Color::blue;
};

/// A shaded band between lo and hi over x (the spread of replicates around their mean line).
struct Band {
  std::vector<double> x, lo, hi;
  Color color = Color::blue;
};

/// A series without a label is drawn but left out of the legend.
struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  std::vector<Bars> bars;
  std::vector<Band> bands;             ///< drawn under the series, translucent
  std::vector<std::string> row_names;  ///< y tick labels for bar rows (bottom to top)
  std::optional<std::pair<double, double>> y_range;
};

struct Figure {
  std::string title;
  int rows = 1, cols = 1;
  int width = 1200, height = 800;  ///< [px]
  std::vector<Panel> panels;       ///< row-major
};

/// The data range of a panel: x and y extents of every series and bar.
struct Extent {
  double x_min, x_max, y_min, y_max;
};
[[nodiscard]] Extent extent(const Panel& p);

/// Where render() puts a panel's legend: in the upper right corner, unless the series and bands cross it and
/// leave the lower right corner freer (curves that rise to the right, like learning curves).
enum class LegendCorner { top_right, bottom_right };
[[nodiscard]] LegendCorner legend_corner(const Panel& p);

/// Writes <stem>.png and <stem>.svg. Throws std::runtime_error when the PLplot drivers are missing.
void render(const Figure& f, const std::filesystem::path& stem);
/// Whether `bytes` are a whole figure of that kind (".png": ends with the IEND chunk; ".svg": with the
/// closing tag): PLplot reports no write error, so a full disk leaves a truncated file that only this tells.
[[nodiscard]] bool complete_figure(std::string_view bytes, std::string_view ext);

}  // namespace gaitsweep::reports
