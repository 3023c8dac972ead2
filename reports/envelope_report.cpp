#include "reports/envelope_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "reports/formatted.hpp"

namespace gaitsweep::reports {
namespace {

std::string with_unit(double v, const std::string& unit) {
  return number_text(v, "%.3g") + (unit.empty() || unit == "-" ? "" : " " + unit);
}

std::string percent(double rate) {
  return number_text(100 * rate, "%.0f") + " %";
}

std::vector<std::string> disturbances_of(const std::vector<engine::EnvelopeCell>& cells) {
  std::vector<std::string> out;
  for (const engine::EnvelopeCell& c : cells) {
    const std::string n(engine::name_of(c.vary));
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  return out;
}

std::vector<std::string> gaits_of(const std::vector<engine::EnvelopeCell>& cells) {
  std::vector<std::string> out;
  for (const engine::EnvelopeCell& c : cells)
    if (std::find(out.begin(), out.end(), c.gait) == out.end()) out.push_back(c.gait);
  return out;
}

}  // namespace

std::string threshold_text(const engine::EnvelopeCell& c) {
  const std::vector<engine::LevelResult> curve = c.curve();
  switch (c.verdict) {
    case engine::EnvelopeCell::Verdict::crossed: {
      std::string text = with_unit(*c.threshold(), c.range.unit) + " (" +
                         number_text(c.bracket->first, "%.3g") + " to " +
                         number_text(c.bracket->second, "%.3g");
      if (const auto band = c.fifty_percent_band(); band && band->first != band->second)
        text +=
            "; ≈ 50 % from " + number_text(band->first, "%.3g") + " to " + number_text(band->second, "%.3g");
      return text + ")";
    }
    case engine::EnvelopeCell::Verdict::falls_undisturbed:
      return "falls undisturbed (" + percent(curve.front().fall_rate()) + " at " +
             with_unit(curve.front().level, c.range.unit) + ")";
    case engine::EnvelopeCell::Verdict::holds_throughout:
      return "holds to " + with_unit(curve.back().level, c.range.unit) + " (" +
             percent(curve.back().fall_rate()) + ")";
  }
  return "";
}

std::string envelope_table(const std::vector<engine::EnvelopeCell>& cells) {
  const std::vector<std::string> vary = disturbances_of(cells), gaits = gaits_of(cells);
  std::ostringstream o;
  o << "| gait |";
  for (const std::string& v : vary) o << ' ' << v << " at 50 % falls |";
  o << "\n|---|";
  for (std::size_t k = 0; k < vary.size(); ++k) o << "---|";
  o << '\n';
  for (const std::string& g : gaits) {
    o << "| " << g << " |";
    for (const std::string& v : vary)
      for (const engine::EnvelopeCell& c : cells)
        if (c.gait == g && engine::name_of(c.vary) == v) o << ' ' << threshold_text(c) << " |";
    o << '\n';
  }
  return o.str();
}

std::string envelope_csv(const std::vector<engine::EnvelopeCell>& cells) {
  std::ostringstream o;
  o << "gait,vary,level,runs,falls,failed,fall_rate,fall_rate_lo95,fall_rate_hi95,v_mean\n";
  for (const engine::EnvelopeCell& c : cells)
    for (const engine::LevelResult& l : c.curve()) {
      const auto [lo, hi] = engine::wilson_interval(l.falls, l.runs);
      o << c.gait << ',' << engine::name_of(c.vary) << ',' << number_text(l.level, "%.17g") << ',' << l.runs
        << ',' << l.falls << ',' << l.failed << ',' << number_text(l.fall_rate(), "%.6g") << ','
        << number_text(lo, "%.6g") << ',' << number_text(hi, "%.6g") << ','
        << (l.falls < l.runs ? number_text(l.v_mean, "%.6g") : "") << '\n';
    }
  return o.str();
}

Figure envelope_figure(const std::vector<engine::EnvelopeCell>& cells) {
  const std::vector<std::string> vary = disturbances_of(cells), gaits = gaits_of(cells);
  const Color colors[] = {Color::blue,   Color::orange, Color::green, Color::red,
                          Color::purple, Color::brown,  Color::grey,  Color::black};
  Figure f;
  f.title = "Fall rate (top; dashed: 50 %) and mean speed (bottom) against the disturbance's level";
  f.rows = 2;
  f.cols = static_cast<int>(vary.size());
  f.width = 600 * f.cols;
  f.height = 900;
  std::vector<Panel> speed(vary.size());
  for (std::size_t k = 0; k < vary.size(); ++k) {
    Panel p;
    p.title = vary[k];
    p.ylabel = "fall rate [-]";
    p.y_range = std::make_pair(-0.02, 1.02);
    speed[k].title = vary[k] + ": mean v_base of the runs that stood";
    speed[k].ylabel = "v_base [m/s]";
    double x_min = INFINITY, x_max = -INFINITY;
    for (std::size_t g = 0; g < gaits.size(); ++g)
      for (const engine::EnvelopeCell& c : cells) {
        if (c.gait != gaits[g] || engine::name_of(c.vary) != vary[k]) continue;
        p.xlabel = vary[k] + (c.range.unit.empty() || c.range.unit == "-" ? "" : " [" + c.range.unit + "]");
        speed[k].xlabel = p.xlabel;
        Series rate{c.gait, {}, {}, colors[g % 8], false, true}, v = rate;
        for (const engine::LevelResult& l : c.curve()) {
          rate.x.push_back(l.level);
          rate.y.push_back(l.fall_rate());
          if (l.falls == l.runs) continue;  // no run stood: no speed
          v.x.push_back(l.level);
          v.y.push_back(l.v_mean);
        }
        x_min = std::min({x_min, c.range.easy, c.range.hard});
        x_max = std::max({x_max, c.range.easy, c.range.hard});
        p.series.push_back(std::move(rate));
        speed[k].series.push_back(std::move(v));
      }
    if (x_min <= x_max)
      p.series.push_back(Series{"50 %", {x_min, x_max}, {0.5, 0.5}, Color::black, true, false});
    f.panels.push_back(std::move(p));
  }
  for (Panel& p : speed) f.panels.push_back(std::move(p));
  return f;
}

void write_envelope_outputs(const std::filesystem::path& dir, const std::vector<engine::EnvelopeCell>& cells,
                            const std::string& settings_line) {
  std::ostringstream md;
  md << "# Robustness envelope\n\n" << settings_line << "\n\n" << envelope_table(cells) << '\n';
  md << "![fall rate against level](envelope.png)\n\n## Every level run\n\n";
  for (const engine::EnvelopeCell& c : cells) {
    md << "**" << c.gait << ", " << engine::name_of(c.vary) << "**: ";
    bool first = true;
    for (const engine::LevelResult& l : c.curve()) {
      md << (first ? "" : "; ") << number_text(l.level, "%.3g") << " → " << l.falls << "/" << l.runs
         << " fell";
      if (l.falls < l.runs) md << ", " << number_text(l.v_mean, "%.2f") << " m/s";
      first = false;
    }
    md << "\n\n";
  }
  engine::write_file(dir / "envelope.md", md.str());
  engine::write_file(dir / "envelope.csv", envelope_csv(cells));
  render(envelope_figure(cells), dir / "envelope");
}

}  // namespace gaitsweep::reports
