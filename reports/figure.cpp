#include "reports/figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <plstream.h>

#include "engine/file_io.hpp"

namespace gaitsweep::reports {
namespace {

// Colour map 0: index 0 is the background, 1 the axes and text, then one colour per Color.
constexpr int kRgb[][3] = {{255, 255, 255}, {30, 30, 30},    {31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                           {214, 39, 40},   {148, 103, 189}, {140, 86, 75},  {127, 127, 127}, {0, 0, 0}};
int index_of(Color c) {
  return 2 + static_cast<int>(c);
}

// The panel's drawn range: the data's, or its fixed y range.
Extent drawn_extent(const Panel& p) {
  Extent e = extent(p);
  if (p.y_range) {
    e.y_min = p.y_range->first;
    e.y_max = p.y_range->second;
  }
  if (!(e.x_max > e.x_min)) e.x_max = e.x_min + 1;
  if (!(e.y_max > e.y_min)) {
    e.y_min -= 0.5;
    e.y_max += 0.5;
  }
  return e;
}

void draw(plstream& pls, const Figure& f, const std::string& device, const std::string& file) {
  pls.sdev(device.c_str());
  pls.sfnam(file.c_str());
  pls.spage(0, 0, f.width, f.height, 0, 0);
  int r[10], g[10], b[10];
  for (int i = 0; i < 10; ++i) {
    r[i] = kRgb[i][0];
    g[i] = kRgb[i][1];
    b[i] = kRgb[i][2];
  }
  pls.scmap0(r, g, b, 10);
  pls.star(f.cols, f.rows);
  pls.schr(0, 0.8);
  for (std::size_t k = 0; k < f.panels.size(); ++k) {
    const Panel& p = f.panels[k];
    pls.adv(0);
    pls.vsta();
    const Extent e = drawn_extent(p);
    const double pad = 0.05 * (e.y_max - e.y_min);
    const bool has_rows = !p.row_names.empty();
    pls.wind(e.x_min, e.x_max, has_rows ? -0.5 : e.y_min - pad,
             has_rows ? p.row_names.size() - 0.5 : e.y_max + pad);
    pls.col0(index_of(Color::grey));
    pls.lsty(3);
    pls.box("g", 0, 0, has_rows ? "" : "g", 0, 0);  // light dotted grid under the data
    pls.lsty(1);
    pls.col0(1);
    pls.box("bcnst", 0, 0, has_rows ? "bc" : "bcnstv", 0, 0);
    if (has_rows)
      for (std::size_t i = 0; i < p.row_names.size(); ++i)
        pls.mtex("lv", 0.0, (i + 0.5) / p.row_names.size(), 1.0, (p.row_names[i] + " ").c_str());
    pls.lab(p.xlabel.c_str(), p.ylabel.c_str(), p.title.c_str());
    for (const Bars& bar : p.bars) {
      pls.col0(index_of(bar.color));
      for (const auto& [x0, x1] : bar.spans) {
        PLFLT xs[4] = {x0, x1, x1, x0},
              ys[4] = {bar.row - 0.35, bar.row - 0.35, bar.row + 0.35, bar.row + 0.35};
        pls.fill(4, xs, ys);
      }
    }
    for (const Band& band : p.bands) {
      if (band.x.size() < 2) continue;
      std::vector<PLFLT> xs(band.x.begin(), band.x.end()), ys(band.lo.begin(), band.lo.end());
      xs.insert(xs.end(), band.x.rbegin(), band.x.rend());
      ys.insert(ys.end(), band.hi.rbegin(), band.hi.rend());
      const int* rgb = kRgb[index_of(band.color)];
      pls.scol0a(index_of(band.color), rgb[0], rgb[1], rgb[2], 0.2);
      pls.col0(index_of(band.color));
      pls.fill(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      pls.scol0a(index_of(band.color), rgb[0], rgb[1], rgb[2], 1.0);
    }
    std::vector<const char*> texts;
    std::vector<PLINT> opts, colors, styles, symbol_colors;
    std::vector<PLFLT> widths, scales;
    std::vector<PLINT> symbol_numbers;
    std::vector<const char*> symbols;
    for (const Series& s : p.series) {
      if (s.x.empty()) continue;
      pls.col0(index_of(s.color));
      pls.lsty(s.dashed ? 2 : 1);
      pls.width(1.5);
      if (s.line) pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
      if (s.points) pls.string(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data(), s.marker.c_str());
      pls.lsty(1);
      if (s.label.empty()) continue;
      texts.push_back(s.label.c_str());
      opts.push_back(PL_LEGEND_LINE);
      colors.push_back(index_of(s.color));
      styles.push_back(s.dashed ? 2 : 1);
      widths.push_back(1.5);
      symbol_colors.push_back(index_of(s.color));
      scales.push_back(1.0);
      symbol_numbers.push_back(1);
      symbols.push_back("");
    }
    const bool labelled =
        std::any_of(p.series.begin(), p.series.end(), [](const Series& s) { return !s.label.empty(); });
    if (labelled && !texts.empty()) {
      PLFLT lw, lh;
      std::vector<PLINT> zeros(texts.size(), 0);
      std::vector<PLFLT> fzeros(texts.size(), 0.0);
      pls.col0(1);
      pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                 (legend_corner(p) == LegendCorner::top_right ? PL_POSITION_TOP : PL_POSITION_BOTTOM) |
                     PL_POSITION_RIGHT | PL_POSITION_INSIDE,
                 0.01, 0.01, 0.08, 0, 1, 1, 0, 0, static_cast<PLINT>(texts.size()), opts.data(), 1.0, 0.7,
                 1.6, 0.0, colors.data(), texts.data(), zeros.data(), zeros.data(), fzeros.data(),
                 fzeros.data(), colors.data(), styles.data(), widths.data(), symbol_colors.data(),
                 scales.data(), symbol_numbers.data(), symbols.data());
    }
  }
}

}  // namespace

LegendCorner legend_corner(const Panel& p) {
  if (!p.row_names.empty()) return LegendCorner::top_right;
  const Extent e = drawn_extent(p);
  // The corners a legend of a few lines takes: the right 40 % of the width, the top or bottom 35 %.
  const double x0 = e.x_max - 0.4 * (e.x_max - e.x_min), dy = 0.35 * (e.y_max - e.y_min);
  long top = 0, bottom = 0;
  auto count = [&](double x, double y) {
    if (!(x >= x0) || !std::isfinite(y)) return;
    top += y >= e.y_max - dy ? 1 : 0;
    bottom += y <= e.y_min + dy ? 1 : 0;
  };
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) count(s.x[i], s.y[i]);
  for (const Band& b : p.bands)
    for (std::size_t i = 0; i < b.x.size() && i < b.lo.size() && i < b.hi.size(); ++i) {
      count(b.x[i], b.lo[i]);
      count(b.x[i], b.hi[i]);
    }
  return bottom < top ? LegendCorner::bottom_right : LegendCorner::top_right;
}

Extent extent(const Panel& p) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Extent e{inf, -inf, inf, -inf};
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      e.x_min = std::min(e.x_min, s.x[i]);
      e.x_max = std::max(e.x_max, s.x[i]);
      e.y_min = std::min(e.y_min, s.y[i]);
      e.y_max = std::max(e.y_max, s.y[i]);
    }
  for (const Band& b : p.bands)
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (!std::isfinite(b.x[i]) || !std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i])) continue;
      e.x_min = std::min(e.x_min, b.x[i]);
      e.x_max = std::max(e.x_max, b.x[i]);
      e.y_min = std::min(e.y_min, b.lo[i]);
      e.y_max = std::max(e.y_max, b.hi[i]);
    }
  for (const Bars& b : p.bars)
    for (const auto& [x0, x1] : b.spans) {
      e.x_min = std::min(e.x_min, x0);
      e.x_max = std::max(e.x_max, x1);
      e.y_min = std::min(e.y_min, static_cast<double>(b.row));
      e.y_max = std::max(e.y_max, static_cast<double>(b.row));
    }
  if (e.x_min > e.x_max) e = Extent{0, 1, 0, 1};
  return e;
}

bool complete_figure(std::string_view bytes, std::string_view ext) {
  if (ext == ".png") {
    static constexpr unsigned char iend[] = {'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    return bytes.size() >= 8 + sizeof iend &&
           std::equal(std::begin(iend), std::end(iend), bytes.end() - sizeof iend,
                      [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); });
  }
  const std::size_t end = bytes.find_last_not_of(" \t\r\n");
  return end != std::string_view::npos && bytes.substr(0, end + 1).ends_with("</svg>");
}

namespace {

// Why a figure could not be written into `dir`: the system's reason for a probe of a figure's size written
// there, else (the probe written) PLplot itself.
std::string figure_failure(const std::filesystem::path& file, const char* device) {
  const std::filesystem::path probe = engine::temp_path_for(file.string() + ".probe");
  try {
    engine::write_file(probe, std::string(1 << 20, '\0'));
  } catch (const engine::IoError& e) {
    std::error_code ec;
    std::filesystem::remove(probe, ec);
    const std::string what = e.what();
    const std::size_t reason = what.rfind("': ");  // "cannot write 'PROBE': REASON"
    return "plot: cannot write " + file.string() + ": " +
           (reason == std::string::npos ? what : what.substr(reason + 3)) +
           " (PLplot reports no write error; a probe written beside it failed so)";
  }
  std::error_code ec;
  std::filesystem::remove(probe, ec);
  return "plot: PLplot did not write a whole " + file.string() + " (is the PLplot " + device +
         " driver installed? see .ci/install-deps.sh)";
}

}  // namespace

void render(const Figure& f, const std::filesystem::path& stem) {
  std::filesystem::create_directories(stem.parent_path().empty() ? "." : stem.parent_path());
  for (const auto& [device, ext] : {std::pair{"pngcairo", ".png"}, std::pair{"svg", ".svg"}}) {
    const std::filesystem::path file = stem.string() + ext;
    const std::filesystem::path temp = engine::temp_path_for(file);
    {
      plstream pls;
      draw(pls, f, device, temp.string());
    }  // the stream writes its file when it ends
    std::error_code ec;
    const bool whole = std::filesystem::is_regular_file(temp, ec) &&
                       complete_figure(engine::read_file(temp, "the figure"), ext);
    if (!whole) {
      std::filesystem::remove(temp, ec);
      throw engine::IoError(figure_failure(file, device));
    }
    engine::commit_file(temp, file);
  }
}

}  // namespace gaitsweep::reports
