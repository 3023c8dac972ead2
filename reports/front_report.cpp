#include "reports/front_report.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/records/atlas_cell.hpp"
#include "engine/records/replicate_stats.hpp"
#include "reports/formatted.hpp"
#include "reports/results_csv.hpp"

namespace gaitsweep::reports {
namespace {

using engine::Front;
using engine::FrontPoint;
using engine::GaitFront;

std::string objective_name(const engine::FrontObjective& o) {
  return o.metric + (o.maximise ? " (max)" : " (min)");
}

// "0.812 ± 0.021" (the interval's half width), or "—".
std::string mean_text(const engine::FrontEstimate& e, std::size_t k, double z) {
  if (!e.mean[k]) return "—";
  return number_text(*e.mean[k]) +
         (e.std_error[k] ? " ± " + number_text(z * *e.std_error[k], "%.2g") : std::string());
}

std::string coordinates(const FrontPoint& p) {
  std::string s;
  for (const auto& [name, v] : p.point) s += (s.empty() ? "" : ", ") + name + " " + number_text(v);
  return s;
}

std::string status_text(const FrontPoint& p) {
  std::string s(engine::name_of(p.status));
  if (p.dominated_by) s += " by " + std::to_string(*p.dominated_by);
  return s;
}

}  // namespace

std::string front_table(const Front& f) {
  const double z = engine::normal_quantile(f.confidence);
  std::ostringstream out;
  for (const GaitFront& g : f.gaits) {
    std::size_t on_front = 0;
    for (const FrontPoint& p : g.points) on_front += p.status == engine::FrontStatus::front;
    out << "### " << g.gait << ": " << on_front << " of " << g.points.size()
        << " validated points on the front (" << g.screened << " screened, " << g.feasible
        << " feasible on the screen's runs)";
    if (g.hypervolume) out << "; hypervolume " << number_text(*g.hypervolume);
    out << "\n\n";
    if (g.points.empty()) {
      out << "No screened point kept every constraint: the gait has no front here.\n\n";
      continue;
    }
    out << "| point | status |";
    for (const auto& o : f.objectives)
      out << " " << objective_name(o) << " ± " << number_text(100 * f.confidence, "%.0f") << " % |";
    out << " falls | screen |";
    out << " coordinates |\n| ---: | --- |";
    for (std::size_t k = 0; k < f.objectives.size(); ++k) out << " ---: |";
    out << " ---: | --- | --- |\n";
    // By the first objective's fresh mean, best first; points no fresh run measured last.
    std::vector<const FrontPoint*> rows;
    for (const FrontPoint& p : g.points) rows.push_back(&p);
    const bool maximise = !f.objectives.empty() && f.objectives[0].maximise;
    std::stable_sort(rows.begin(), rows.end(), [&](const FrontPoint* a, const FrontPoint* b) {
      const auto& x = a->fresh.mean.at(0);
      const auto& y = b->fresh.mean.at(0);
      if (!x || !y) return x.has_value() && !y.has_value();
      return maximise ? *x > *y : *x < *y;
    });
    for (const FrontPoint* row : rows) {
      const FrontPoint& p = *row;
      out << "| " << p.candidate << " | " << status_text(p) << " |";
      for (std::size_t k = 0; k < f.objectives.size(); ++k) out << " " << mean_text(p.fresh, k, z) << " |";
      out << " " << p.fresh.falls << "/" << p.fresh.runs << " |";
      std::string screen;
      for (std::size_t k = 0; k < f.objectives.size(); ++k)
        screen += (k ? ", " : "") + (p.screen.mean[k] ? number_text(*p.screen.mean[k]) : std::string("—"));
      out << " " << screen << " (" << p.screen.runs << " runs) | " << coordinates(p) << " |\n";
    }
    out << "\n";
  }
  if (f.validated)
    out << "Fresh means over " << f.holdout << " replicates no screen run used, with their ";
  else
    out << "Not validated (\"front\": false): the screen's own means, with the luck of picking the best of "
           "many, and their ";
  out << number_text(100 * f.confidence, "%.0f")
      << " % intervals; objectives over the runs that did not fall. front: no validated point dominates it; "
         "tied: one dominates it on the means, within the intervals; dominated: beyond them in one objective "
         "at "
         "least; infeasible: its fresh runs break a constraint";
  if (!f.constraints.empty()) {
    std::string c;
    for (const std::string& s : f.constraints) c += (c.empty() ? "" : ", ") + s;
    out << " (" << c << ")";
  }
  out << ".\n";
  return out.str();
}

std::string front_csv(const Front& f) {
  const double z = engine::normal_quantile(f.confidence);
  std::ostringstream out;
  out << "gait,candidate,status,dominated_by";
  for (const auto& o : f.objectives)
    out << "," << o.metric << "," << o.metric << "_half_width," << o.metric << "_screen";
  out << ",runs,falls";
  std::vector<std::string> dims;
  for (const GaitFront& g : f.gaits)
    for (const FrontPoint& p : g.points)
      for (const auto& [name, v] : p.point)
        if (std::find(dims.begin(), dims.end(), name) == dims.end()) dims.push_back(name);
  for (const std::string& d : dims) out << "," << d;
  out << "\n";
  const auto opt = [](const std::optional<double>& v, double scale = 1.0) {
    return v ? number_text(scale * *v, "%.10g") : std::string();
  };
  for (const GaitFront& g : f.gaits)
    for (const FrontPoint& p : g.points) {
      out << g.gait << "," << p.candidate << "," << engine::name_of(p.status) << ","
          << (p.dominated_by ? std::to_string(*p.dominated_by) : std::string());
      for (std::size_t k = 0; k < f.objectives.size(); ++k)
        out << "," << opt(p.fresh.mean[k]) << "," << opt(p.fresh.std_error[k], z) << ","
            << opt(p.screen.mean[k]);
      out << "," << p.fresh.runs << "," << p.fresh.falls;
      for (const std::string& d : dims) {
        out << ",";
        for (const auto& [name, v] : p.point)
          if (name == d) out << number_text(v, "%.10g");
      }
      out << "\n";
    }
  return out.str();
}

Figure front_figure(const Front& f) {
  const Color colors[] = {Color::blue,   Color::orange, Color::green, Color::red,
                          Color::purple, Color::brown,  Color::grey,  Color::black};
  const double z = engine::normal_quantile(f.confidence);
  Figure fig;
  fig.title =
      "Pareto fronts, validated on fresh replicates (crosses: " + number_text(100 * f.confidence, "%.0f") +
      " % intervals; dots: the screen's feasible points)";
  Panel p;
  p.title = "Pareto fronts on fresh replicates (o; crosses: " + number_text(100 * f.confidence, "%.0f") +
            " % intervals; dots: the screen's feasible points)";
  p.xlabel = f.objectives.size() > 0 ? objective_name(f.objectives[0]) : "";
  p.ylabel = f.objectives.size() > 1 ? objective_name(f.objectives[1]) : "";
  for (std::size_t g = 0; g < f.gaits.size() && f.objectives.size() >= 2; ++g) {
    const GaitFront& gf = f.gaits[g];
    const Color c = colors[g % 8];
    Series cloud{"", {}, {}, c, false, true};
    cloud.marker = ".";
    cloud.line = false;
    for (const std::vector<double>& m : gf.cloud) {
      cloud.x.push_back(m[0]);
      cloud.y.push_back(m[1]);
    }
    if (!cloud.x.empty()) p.series.push_back(std::move(cloud));
    // The validated points that stay feasible, joined in order of the first objective; each with its
    // interval as a cross.
    std::vector<const FrontPoint*> kept;
    for (const FrontPoint& q : gf.points)
      if (q.status != engine::FrontStatus::infeasible && q.fresh.mean[0] && q.fresh.mean[1])
        kept.push_back(&q);
    std::sort(kept.begin(), kept.end(), [](const FrontPoint* a, const FrontPoint* b) {
      return *a->fresh.mean[0] < *b->fresh.mean[0] ||
             (*a->fresh.mean[0] == *b->fresh.mean[0] && a->candidate < b->candidate);
    });
    Series front{gf.gait, {}, {}, c, false, true};
    front.marker = "o";
    for (const FrontPoint* q : kept) {
      const double x = *q->fresh.mean[0], y = *q->fresh.mean[1];
      if (q->status == engine::FrontStatus::front) {
        front.x.push_back(x);
        front.y.push_back(y);
      }
      const double hx = z * q->fresh.std_error[0].value_or(0.0), hy = z * q->fresh.std_error[1].value_or(0.0);
      p.series.push_back(Series{"", {x - hx, x + hx}, {y, y}, c, false, false});
      p.series.push_back(Series{"", {x, x}, {y - hy, y + hy}, c, false, false});
    }
    if (!front.x.empty()) p.series.push_back(std::move(front));
  }
  fig.panels.push_back(std::move(p));
  return fig;
}

void write_front_outputs(const std::filesystem::path& dir, const Front& f,
                         const engine::SearchOutputsSpec& outputs) {
  std::ostringstream md;
  md << "# Pareto fronts\n\nObjectives: ";
  for (std::size_t k = 0; k < f.objectives.size(); ++k)
    md << (k ? ", " : "") << objective_name(f.objectives[k]);
  md << ".\n\n" << front_table(f) << "\n![fronts](front.png)\n";
  engine::write_file(dir / "front.md", md.str());
  engine::write_file(dir / "front.csv", front_csv(f));
  engine::write_file(dir / "front.json", engine::to_json(f).dump(1) + "\n");
  render(front_figure(f), dir / "front");
  (void)write_results_csv(dir / "results.jsonl", dir / "results.csv", outputs.dimensions, outputs.filter);
}

}  // namespace gaitsweep::reports
