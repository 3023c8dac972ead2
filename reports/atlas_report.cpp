#include "reports/atlas_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "engine/file_io.hpp"
#include "engine/records/replicate_stats.hpp"
#include "reports/formatted.hpp"
#include "reports/html_page.hpp"

namespace gaitsweep::reports {
namespace {

using engine::Atlas;
using engine::AtlasCell;
using engine::AtlasEstimate;

std::string speed_range(double lo, double hi) {
  return number_text(lo, "%.2f") + "–" + number_text(hi, "%.2f") + " m/s";
}

const AtlasCell* cell_of(const Atlas& a, const std::string& gait, int band) {
  for (const AtlasCell& c : a.cells)
    if (c.gait == gait && c.band == band) return &c;
  return nullptr;
}

std::vector<std::string> gaits_of(const Atlas& a) {
  std::vector<std::string> out;
  for (const AtlasCell& c : a.cells)
    if (std::find(out.begin(), out.end(), c.gait) == out.end()) out.push_back(c.gait);
  for (const engine::AtlasPreset& p : a.presets)
    if (std::find(out.begin(), out.end(), p.gait) == out.end()) out.push_back(p.gait);
  return out;
}

// A Markdown table as an HTML table (the report's tables are ours: "| a | b |" rows, the second the rule;
// no cell holds a bar).
std::string html_table(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line, out = "<table>\n";
  for (int row = 0; std::getline(in, line); ++row) {
    if (row == 1 || line.size() < 2 || line.front() != '|') continue;
    const std::string cell = row == 0 ? "th" : "td";
    out += "<tr>";
    for (std::size_t at = 1, bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1) {
      std::string text = line.substr(at, bar - at);
      const std::size_t first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
      text = first == std::string::npos ? "" : text.substr(first, last - first + 1);
      out += "<" + cell + ">" + markup_escaped(text) + "</" + cell + ">";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

std::string cot_text(const AtlasEstimate& e, double confidence) {
  const double half = engine::normal_quantile(confidence) * e.cot_std_error;
  return number_text(e.cot_mean, "%.3f") + " ± " + number_text(e.cot_std_error, "%.3f") + " [" +
         number_text(e.cot_mean - half, "%.3f") + ", " + number_text(e.cot_mean + half, "%.3f") + "]";
}

std::string atlas_bands_table(const Atlas& a) {
  const double conf = a.settings.confidence;
  const bool checked = !a.settings.check_backend.empty();
  std::ostringstream o;
  o << "| speed band | cheapest gait | CoT ± s.e. [" << number_text(100 * conf, "%.0f")
    << " %] | its speed | runner-up | CoT ± s.e. | difference [" << number_text(100 * conf, "%.0f")
    << " %] | separated | other gaits (CoT) |"
    << (checked ? " " + a.settings.check_backend + " agrees |" : "") << "\n";
  o << "| --- | --- | ---: | ---: | --- | ---: | ---: | --- | --- |" << (checked ? " --- |" : "") << "\n";
  for (const engine::AtlasBand& b : a.bands) {
    const AtlasCell* first = cell_of(a, b.gaits.front(), b.band);
    o << "| " << speed_range(b.v_lo, b.v_hi) << " | " << b.gaits.front() << " | "
      << cot_text(*first->claim, conf) << " | " << number_text(first->claim->v_mean, "%.3f") << " m/s | ";
    if (b.gaits.size() >= 2) {
      const AtlasCell* second = cell_of(a, b.gaits[1], b.band);
      const double half = engine::normal_quantile(conf) * *b.difference_std_error;
      o << b.gaits[1] << " | " << number_text(second->claim->cot_mean, "%.3f") << " ± "
        << number_text(second->claim->cot_std_error, "%.3f") << " | " << number_text(*b.difference, "%.3f")
        << " [" << number_text(*b.difference - half, "%.3f") << ", "
        << number_text(*b.difference + half, "%.3f") << "] | " << (b.separated ? "**yes**" : "no") << " | ";
      for (std::size_t k = 2; k < b.gaits.size(); ++k)
        o << (k > 2 ? ", " : "") << b.gaits[k] << " ("
          << number_text(cell_of(a, b.gaits[k], b.band)->claim->cot_mean, "%.3f") << ")";
      o << " |";
    } else {
      o << "— | — | — | only gait | — |";
    }
    if (checked)
      o << ' '
        << (b.engines_agree.value_or(false)
                ? "yes"
                : "**no**: " + b.check_cheapest.value_or(std::string("none")) + " is its cheapest")
        << " |";
    o << '\n';
  }
  return o.str();
}

std::string atlas_switches_text(const Atlas& a) {
  std::ostringstream o;
  for (const engine::AtlasSwitch& s : a.switches) {
    o << "- " << s.from_gait << " → " << s.to_gait << " between " << number_text(s.v_below, "%.2f") << " and "
      << number_text(s.v_above, "%.2f") << " m/s";
    if (s.v_cross) o << " (their claims cross at " << number_text(*s.v_cross, "%.2f") << " m/s)";
    if (s.decided)
      o << "; decided: both bands' cheapest are separated from their runner-up"
        << (s.engines_agree ? " and both engines rank them cheapest" : "");
    else if (!s.separated)
      o << "; undecided: a band's cheapest is not separated from its runner-up";
    else
      o << "; undecided: the engines disagree on a band's cheapest";
    o << '\n';
  }
  if (a.switches.empty()) o << "- none: the cheapest gait does not change between neighbouring bands\n";
  return o.str();
}

std::string atlas_check_table(const Atlas& a) {
  if (a.settings.check_backend.empty()) return "";
  const double conf = a.settings.confidence;
  std::ostringstream o;
  o << "| gait | speed band | speed: claim, " << a.settings.check_backend
    << " [m/s] | CoT: claim | CoT: " << a.settings.check_backend << " | falls in " << a.settings.check_backend
    << " | agree |\n"
    << "| --- | --- | ---: | ---: | ---: | ---: | --- |\n";
  for (const AtlasCell& c : a.cells) {
    if (!c.check) continue;
    o << "| " << c.gait << " | " << speed_range(c.v_lo, c.v_hi) << " | "
      << number_text(c.claim->v_mean, "%.3f") << ", " << number_text(c.check->v_mean, "%.3f") << " | "
      << cot_text(*c.claim, conf) << " | "
      << (c.check->measured ? cot_text(*c.check, conf) : std::string("—")) << " | "
      << (c.check->measured ? number_text(c.check->cot_mean / c.claim->cot_mean, "%.2f") : std::string("—"))
      << " | " << c.check->falls << "/" << c.check->runs << " | "
      << (c.engines_agree.value_or(false) ? "yes" : "**no**") << " |\n";
  }
  return o.str();
}

std::string atlas_ramp_table(const Atlas& a) {
  if (a.ramps.empty()) return "";
  std::ostringstream o;
  o << "| speed band | commanded [m/s] |";
  for (const engine::AtlasRamp& r : a.ramps) o << ' ' << r.schedule << ": CoT, falls |";
  o << "\n| --- | ---: |";
  for (std::size_t k = 0; k < a.ramps.size(); ++k) o << " ---: |";
  o << '\n';
  const auto cell_text = [](const engine::AtlasRampSegment& g) {
    std::string t = g.estimate.measured ? number_text(g.estimate.cot_mean, "%.3f") + " ± " +
                                              number_text(g.estimate.cot_std_error, "%.3f")
                                        : std::string("—");
    t += ", " + std::to_string(g.estimate.falls) + "/" + std::to_string(g.estimate.runs);
    if (g.switch_falls) t += " (" + std::to_string(g.switch_falls) + " in the switch)";
    return t;
  };
  std::vector<const engine::AtlasRampSegment*> last(a.ramps.size(), nullptr);
  for (const engine::AtlasBand& b : a.bands) {
    const double centre = 0.5 * (b.v_lo + b.v_hi);
    o << "| " << speed_range(b.v_lo, b.v_hi) << " | " << number_text(centre, "%.2f") << " |";
    for (std::size_t k = 0; k < a.ramps.size(); ++k) {
      // The segment that runs while the command is at the band's centre.
      const engine::AtlasRampSegment* seg = &a.ramps[k].segments.front();
      for (const engine::AtlasRampSegment& g : a.ramps[k].segments)
        if (g.v_command <= centre) seg = &g;
      const bool same = seg == last[k];
      last[k] = seg;
      o << ' ' << (k == 0 ? seg->label + ": " : "") << (same ? "↑ " : "") << cell_text(*seg) << " |";
    }
    o << '\n';
  }
  o << "| whole ramp | |";
  for (const engine::AtlasRamp& r : a.ramps) {
    int switch_falls = 0;
    for (const engine::AtlasRampSegment& g : r.segments) switch_falls += g.switch_falls;
    o << " **"
      << (r.whole.measured
              ? number_text(r.whole.cot_mean, "%.3f") + " ± " + number_text(r.whole.cot_std_error, "%.3f")
              : std::string("—"))
      << "** at " << number_text(r.whole.v_mean, "%.2f") << " m/s, " << r.whole.falls << "/" << r.whole.runs
      << " fell, " << switch_falls << " in a switch |";
  }
  return o.str() + '\n';
}

std::string atlas_csv(const Atlas& a) {
  std::ostringstream o;
  o << "gait,band,v_lo,v_hi,verdict,cheapest,candidate,point,runs,falls,v_mean,v_std_error,cot_mean,"
       "cot_std_error,cot_low,cot_high,check_falls,check_v_mean,check_cot_mean,check_cot_std_error,"
       "engines_agree\n";
  const double z = engine::normal_quantile(a.settings.confidence);
  for (const AtlasCell& c : a.cells) {
    bool cheapest = false;
    for (const engine::AtlasBand& b : a.bands)
      if (b.band == c.band && b.gaits.front() == c.gait) cheapest = true;
    o << c.gait << ',' << c.band << ',' << number_text(c.v_lo, "%.6g") << ',' << number_text(c.v_hi, "%.6g")
      << ',' << '"' << engine::verdict_name(c.verdict) << '"' << ',' << (cheapest ? "yes" : "no") << ',';
    if (!c.chosen || !c.claim) {
      o << ",,,,,,,,,,,,,,\n";
      continue;
    }
    const engine::AtlasPoint& p = c.contenders[*c.chosen];
    o << p.candidate << ",\"";
    for (std::size_t k = 0; k < p.point.size(); ++k)
      o << (k ? " " : "") << p.point[k].first << '=' << number_text(p.point[k].second, "%.6g");
    const AtlasEstimate& e = *c.claim;
    o << "\"," << e.runs << ',' << e.falls << ',' << number_text(e.v_mean, "%.6g") << ','
      << number_text(e.v_std_error, "%.6g") << ',' << number_text(e.cot_mean, "%.6g") << ','
      << number_text(e.cot_std_error, "%.6g") << ',' << number_text(e.cot_mean - z * e.cot_std_error, "%.6g")
      << ',' << number_text(e.cot_mean + z * e.cot_std_error, "%.6g") << ',';
    if (c.check)
      o << c.check->falls << ',' << number_text(c.check->v_mean, "%.6g") << ','
        << number_text(c.check->cot_mean, "%.6g") << ',' << number_text(c.check->cot_std_error, "%.6g") << ','
        << (c.engines_agree.value_or(false) ? "yes" : "no");
    else
      o << ",,,,";
    o << '\n';
  }
  return o.str();
}

Figure atlas_figure(const Atlas& a) {
  const Color colors[] = {Color::blue,   Color::orange, Color::green, Color::red,
                          Color::purple, Color::brown,  Color::grey,  Color::black};
  const double z = engine::normal_quantile(a.settings.confidence);
  Figure f;
  f.title = "Cost of transport against forward speed: the cheapest validated point per band (band: " +
            number_text(100 * a.settings.confidence, "%.0f") + " % interval; o: the gait's preset)";
  f.width = 1200;
  f.height = 800;
  Panel p;
  p.title = "gait atlas";
  p.xlabel = "mean forward speed [m/s]";
  p.ylabel = "cost of transport (eq. 27) [-]";
  const std::vector<std::string> gaits = gaits_of(a);
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    // One curve per run of neighbouring bands: a band without a cell that holds breaks it.
    std::vector<std::pair<Series, Band>> runs;
    int last_band = -2;
    for (const AtlasCell& c : a.cells) {
      if (c.gait != gaits[g] || c.verdict != AtlasCell::Verdict::holds) continue;
      if (c.band != last_band + 1)
        runs.emplace_back(Series{runs.empty() ? gaits[g] : "", {}, {}, colors[g % 8], false, true},
                          Band{{}, {}, {}, colors[g % 8]});
      last_band = c.band;
      auto& [curve, band] = runs.back();
      curve.x.push_back(c.claim->v_mean);
      curve.y.push_back(c.claim->cot_mean);
      band.x.push_back(c.claim->v_mean);
      band.lo.push_back(c.claim->cot_mean - z * c.claim->cot_std_error);
      band.hi.push_back(c.claim->cot_mean + z * c.claim->cot_std_error);
    }
    for (auto& [curve, band] : runs) {
      p.series.push_back(std::move(curve));
      if (band.x.size() >= 2) p.bands.push_back(std::move(band));
    }
    for (const engine::AtlasPreset& pr : a.presets)
      if (pr.gait == gaits[g] && pr.estimate.measured > 0) {
        Series preset{"", {pr.estimate.v_mean}, {pr.estimate.cot_mean}, colors[g % 8], false, true};
        preset.marker = "o";
        p.series.push_back(std::move(preset));
      }
  }
  f.panels.push_back(std::move(p));
  return f;
}

void write_atlas_outputs(const std::filesystem::path& dir, const Atlas& a, const std::string& settings_line) {
  const double conf = a.settings.confidence;
  std::ostringstream presets;
  presets << "| preset | runs | falls | speed [m/s] | CoT ± s.e. [" << number_text(100 * conf, "%.0f")
          << " %] |\n"
          << "| --- | ---: | ---: | ---: | ---: |\n";
  for (const engine::AtlasPreset& p : a.presets)
    presets << "| " << p.gait << " | " << p.estimate.runs << " | " << p.estimate.falls << " | "
            << number_text(p.estimate.v_mean, "%.3f") << " | "
            << (p.estimate.measured ? cot_text(p.estimate, conf) : std::string("—")) << " |\n";
  std::ostringstream cells;
  cells << "| gait | speed band | verdict | claim: speed [m/s] | CoT ± s.e. | falls | point |\n"
        << "| --- | --- | --- | ---: | ---: | ---: | --- |\n";
  for (const AtlasCell& c : a.cells) {
    cells << "| " << c.gait << " | " << speed_range(c.v_lo, c.v_hi) << " | "
          << engine::verdict_name(c.verdict) << " | ";
    if (c.claim) {
      const engine::AtlasPoint& p = c.contenders[*c.chosen];
      cells << number_text(c.claim->v_mean, "%.3f") << " | " << cot_text(*c.claim, conf) << " | "
            << c.claim->falls << "/" << c.claim->runs << " | candidate " << p.candidate << ":";
      for (const auto& [name, value] : p.point) cells << ' ' << name << '=' << number_text(value, "%.4g");
    } else {
      cells << "— | — | — | " << c.contenders.size() << " contenders";
    }
    cells << " |\n";
  }
  const std::string bands = atlas_bands_table(a), switches = atlas_switches_text(a);
  std::ostringstream md;
  md << "# Gait atlas: the cheapest gait at each speed\n\n"
     << settings_line << "\n\n## The cheapest gait per speed band\n\n"
     << bands << "\n![CoT against speed](atlas.png)\n\n## Where the cheapest gait changes\n\n"
     << switches << "\n## The presets on the same hold-out replicates\n\n"
     << presets.str();
  const std::string check = atlas_check_table(a);
  if (!check.empty())
    md << "\n## Every cell that holds, re-scored in " << a.settings.check_backend
       << " on the same hold-out replicates\n\n"
       << check;
  const std::string ramp = atlas_ramp_table(a);
  if (!ramp.empty())
    md << "\n## The speed ramp: the atlas's schedule beside each gait's own\n\n"
       << "A speed command from " << number_text(a.bands.front().v_lo, "%.2f") << " to "
       << number_text(a.bands.back().v_hi, "%.2f") << " m/s, "
       << number_text(a.settings.ramp_seconds_per_band, "%.3g")
       << " s per band (`gaitsweep run --schedule atlas:DIR` runs it; `atlas:DIR:GAIT` a gait's own); per "
          "band "
          "the segment the command is in (↑: the segment above goes on), its CoT over the runs that stood "
          "through it (± s.e.) and the falls in it; last, the whole ramp's CoT and mean forward speed: a "
          "schedule whose gait has no point in a band runs on its slower point, so compare at the speed "
          "reached.\n\n"
       << ramp;
  md << "\n## Every cell\n\n" << cells.str();
  engine::write_file(dir / "atlas.md", md.str());
  engine::write_file(dir / "atlas.csv", atlas_csv(a));
  engine::write_file(dir / "atlas.json", engine::to_json(a).dump(2) + '\n');
  render(atlas_figure(a), dir / "atlas");
  std::string svg = engine::read_file(dir / "atlas.svg", "atlas.svg");
  if (const std::size_t at = svg.find("<svg"); at != std::string::npos) svg = svg.substr(at);
  std::ostringstream html;
  html
      << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>gaitsweep atlas</title>\n"
      << "<style>body{font-family:sans-serif;max-width:1250px;margin:1em auto}table{border-collapse:collapse}"
      << "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}svg{max-width:100%;height:auto}</style>"
      << "</head><body>\n<h1>Gait atlas: the cheapest gait at each speed</h1>\n<p>"
      << markup_escaped(settings_line) << "</p>\n<h2>The cheapest gait per speed band</h2>\n"
      << html_table(bands) << "<figure>" << svg
      << "</figure>\n<h2>Where the cheapest gait changes</h2>\n<ul>\n";
  std::istringstream lines(switches);
  for (std::string line; std::getline(lines, line);)
    html << "<li>" << markup_escaped(line.substr(std::min<std::size_t>(2, line.size()))) << "</li>\n";
  html << "</ul>\n<h2>The presets on the same hold-out replicates</h2>\n" << html_table(presets.str());
  if (!check.empty())
    html << "<h2>Every cell that holds, re-scored in " << markup_escaped(a.settings.check_backend)
         << "</h2>\n"
         << html_table(check);
  if (!ramp.empty())
    html << "<h2>The speed ramp: the atlas's schedule beside each gait's own</h2>\n" << html_table(ramp);
  html << "<h2>Every cell</h2>\n" << html_table(cells.str()) << "</body></html>\n";
  engine::write_file(dir / "report.html", html.str());
}

}  // namespace gaitsweep::reports
