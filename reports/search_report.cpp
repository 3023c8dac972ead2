#include "reports/search_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "engine/records/validation.hpp"
#include "reports/figure.hpp"
#include "reports/formatted.hpp"
#include "reports/validation_summary.hpp"

namespace gaitsweep::reports {
namespace {

constexpr int kBins = 10;

std::size_t slot(const ReportAxis& a, double v) {
  if (!a.values.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < a.values.size(); ++i)
      if (std::abs(a.values[i] - v) < std::abs(a.values[best] - v)) best = i;
    return best;
  }
  const double f = a.max > a.min ? (v - a.min) / (a.max - a.min) : 0.0;
  return static_cast<std::size_t>(std::clamp(static_cast<int>(f * kBins), 0, kBins - 1));
}

std::string opt_num(const std::optional<double>& v) {
  return v ? number_text(*v) : "—";
}

}  // namespace

SearchReport build_search_report(const std::filesystem::path& log, const std::vector<std::string>& gaits,
                                 const std::vector<ReportAxis>& axes, std::size_t top_n, bool replicated,
                                 engine::ScoreKind score, const engine::RecordFilter& filter) {
  SearchReport r;
  r.score = score;
  if (replicated) {
    const std::vector<CandidateRow> rows = engine::candidate_table(log, gaits, score, filter);
    r.top_candidates.resize(gaits.size());
    for (std::size_t g = 0; g < gaits.size(); ++g) {
      std::vector<CandidateRow> ranked = engine::ranked_candidates(rows, g);
      if (ranked.size() > top_n) ranked.resize(top_n);
      r.top_candidates[g] = std::move(ranked);
    }
  }
  r.gaits = gaits;
  r.axes = axes;
  r.outcomes.resize(gaits.size());
  r.sensitivity.resize(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::size_t n = axes[a].values.empty() ? kBins : axes[a].values.size();
    r.sensitivity[a].assign(gaits.size(), std::vector<SensitivityCell>(n));
    for (auto& per_gait : r.sensitivity[a])
      for (std::size_t k = 0; k < n; ++k)
        per_gait[k].value = axes[a].values.empty()
                                ? axes[a].min + (k + 0.5) * (axes[a].max - axes[a].min) / kBins
                                : axes[a].values[k];
  }
  std::vector<std::vector<engine::RunRecord>> top(gaits.size());
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& rec) {
        const std::size_t g = rec.gait_index;
        if (g >= gaits.size()) return;
        r.outcomes[g].add(rec.result.status);
        if (engine::is_validation_run(rec)) return;
        const double objective = engine::ranking_objective(rec).value_or(0.0);
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const std::optional<double> v = rec.point_value(axes[a].name);
          if (!v) continue;
          SensitivityCell& c = r.sensitivity[a][g][slot(axes[a], *v)];
          c.best = c.runs == 0 ? objective : std::max(c.best, objective);
          c.mean += (objective - c.mean) / static_cast<double>(++c.runs);
        }
        if (!engine::ranking_objective(rec)) return;
        std::vector<engine::RunRecord>& t = top[g];
        t.push_back(rec);
        std::stable_sort(t.begin(), t.end(), engine::ranks_above);
        if (t.size() > top_n) t.pop_back();
      },
      &r.scan, filter);
  r.top = std::move(top);
  return r;
}

namespace {

// Runs by outcome per gait.
void outcomes_section(std::ostringstream& md, const SearchReport& r) {
  md << "## Outcomes\n\n| gait | runs | finished | fallen | failed |\n|---|---:|---:|---:|---:|\n";
  for (std::size_t g = 0; g < r.gaits.size(); ++g) {
    const auto& o = r.outcomes[g];
    md << "| " << r.gaits[g] << " | " << o.runs << " | " << o.finished << " | " << o.fallen << " | "
       << o.failed << " |\n";
  }
  md << "\nFinished: walked the whole duration. Fallen: the framework's rule fired (tilt over 31.8° or trunk "
        "below "
        "0.18 m). Failed: the simulation blew up (see the failure column of results.csv).\n\n";
}

// The validation stage's verdicts (when it ran).
void validation_section(std::ostringstream& md, const SearchReport& r) {
  if (const std::string table = validation_markdown(r.gaits, r.validation); !table.empty()) {
    md << "## The answer, validated on fresh replicates\n\nEach gait's best candidates by the search's score "
          "and its hand-tuned preset (the incumbent), re-run from CPG starts no search run used; replicate k "
          "of "
          "each starts the same way, so differences are paired. The candidates the leader beat at the stated "
          "confidence dropped out; the rest ran on up to the validation's maximum. The answer is the preset "
          "unless a candidate beat it on those paired runs. ± is the standard error, [ ] the confidence "
          "interval.\n\n"
       << table << "\n";
  }
}

// The answer beside the baseline presets (report --baselines).
void comparison_section(std::ostringstream& md, const SearchReport& r) {
  if (!r.comparison.empty()) {
    md << "## The search's answer beside the baselines, re-run with " << r.comparison_replicates
       << " fresh replicates\n\nEach gait's best candidate and every baseline preset, under the search's "
          "base, "
          "from CPG starts no search run used (so the pick's score is free of the winner's curse). ± is the "
          "standard error.\n\n| gait | what | "
       << engine::name_of(r.score)
       << " objective | mean ± s.e. | fell | v_base [m/s] |\n|---|---|---:|---:|---:|---:|\n";
    for (const SearchReport::Comparison& c : r.comparison)
      md << "| " << r.gaits[c.gait_index] << " | " << (c.found ? "**" + c.label + "**" : c.label) << " | "
         << number_text(c.stats.score, "%.2f") << " | " << number_text(c.stats.mean, "%.2f") << " ± "
         << number_text(c.stats.std_error, "%.2f") << " | " << number_text(100 * c.stats.fall_rate, "%.0f")
         << " % | " << number_text(c.v_base_mean, "%.3f") << " |\n";
    md << "\n";
  }
}

// The best candidates per gait over their replicates (searches with replicates).
void candidates_section(std::ostringstream& md, const SearchReport& r) {
  if (!r.top_candidates.empty()) {
    md << "## Best candidates per gait, over their replicates\n\nEach point ran several times with "
          "independent "
          "CPG starts; ranked by the "
       << engine::name_of(r.score)
       << " objective at the highest fidelity reached, among the points with the most replicates. ± is the "
          "standard error of the mean.\n\n";
    for (std::size_t g = 0; g < r.gaits.size(); ++g) {
      md << "### " << r.gaits[g] << "\n\n| rank | candidate |";
      for (const ReportAxis& a : r.axes) md << " " << a.name << " |";
      md << " runs | mean ± s.e. | score | fell | v_base [m/s] |\n|---:|---:|";
      for (std::size_t a = 0; a < r.axes.size(); ++a) md << "---:|";
      md << "---:|---:|---:|---:|---:|\n";
      for (std::size_t k = 0; k < r.top_candidates[g].size(); ++k) {
        const CandidateRow& c = r.top_candidates[g][k];
        md << "| " << k + 1 << " | " << c.candidate << (c.rung ? " (" + number_text(*c.rung) + " s)" : "")
           << " |";
        for (const ReportAxis& a : r.axes) {
          nlohmann::json v;
          for (const auto& [name, x] : c.point)
            if (name == a.name) v = x;
          md << " " << (v.is_number() ? number_text(v.get<double>()) : v.is_null() ? "—" : v.dump()) << " |";
        }
        md << " " << c.stats.runs << " | " << number_text(c.stats.mean, "%.2f") << " ± "
           << number_text(c.stats.std_error, "%.2f") << " | " << number_text(c.stats.score, "%.2f") << " | "
           << number_text(100 * c.stats.fall_rate, "%.0f") << " % | " << number_text(c.v_base_mean, "%.3f")
           << " |\n";
      }
      md << "\n";
    }
  }
}

// The best single runs per gait.
void top_runs_section(std::ostringstream& md, const SearchReport& r) {
  md << "## Top runs per gait\n\n";
  for (std::size_t g = 0; g < r.gaits.size(); ++g) {
    md << "### " << r.gaits[g] << "\n\n| rank | run id |";
    for (const ReportAxis& a : r.axes) md << " " << a.name << " |";
    md << " objective | v_base [m/s] | CoT | D | status |\n|---:|---|";
    for (std::size_t a = 0; a < r.axes.size(); ++a) md << "---:|";
    md << "---:|---:|---:|---:|---|\n";
    for (std::size_t k = 0; k < r.top[g].size(); ++k) {
      const engine::RunRecord& l = r.top[g][k];
      md << "| " << k + 1 << " | `" << l.run_id << "` |";
      for (const ReportAxis& a : r.axes) md << " " << opt_num(l.point_value(a.name)) << " |";
      md << " " << number_text(l.result.objective) << " | " << number_text(l.result.v_base) << " | "
         << opt_num(l.result.cot) << " | " << opt_num(l.result.duty_ratio) << " | "
         << engine::name_of(l.result.status) << " |\n";
    }
    md << "\n";
  }
}

// The objective by parameter value, with its plot.
void sensitivity_section(std::ostringstream& md, const SearchReport& r) {
  md << "## Sensitivity: objective (eq. 16) by parameter value\n\nMean and best objective over every run "
        "with that "
        "value (failed runs count as 0).\n\n";
  for (std::size_t a = 0; a < r.axes.size(); ++a) {
    md << "### " << r.axes[a].name << "\n\n![objective against " << r.axes[a].name << "](plots/sensitivity_"
       << r.axes[a].name << ".png)\n\n| " << r.axes[a].name << " |";
    for (const std::string& g : r.gaits) md << " " << g << " mean | " << g << " best | runs |";
    md << "\n|---:|";
    for (std::size_t g = 0; g < r.gaits.size(); ++g) md << "---:|---:|---:|";
    md << "\n";
    const std::size_t n = r.sensitivity[a].empty() ? 0 : r.sensitivity[a][0].size();
    for (std::size_t k = 0; k < n; ++k) {
      md << "| " << number_text(r.sensitivity[a][0][k].value) << " |";
      for (std::size_t g = 0; g < r.gaits.size(); ++g) {
        const SensitivityCell& c = r.sensitivity[a][g][k];
        md << " " << (c.runs ? number_text(c.mean, "%.2f") : "—") << " | "
           << (c.runs ? number_text(c.best, "%.2f") : "—") << " | " << c.runs << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
}

}  // namespace

std::string search_report_markdown(const SearchReport& r, const std::string& title) {
  std::ostringstream md;
  md << "# " << title << "\n\n";
  outcomes_section(md, r);
  validation_section(md, r);
  comparison_section(md, r);
  candidates_section(md, r);
  top_runs_section(md, r);
  sensitivity_section(md, r);
  return md.str();
}

void write_search_report(const SearchReport& r, const std::filesystem::path& dir, const std::string& title) {
  const Color colors[] = {Color::blue, Color::orange, Color::green, Color::red, Color::purple, Color::brown};
  for (std::size_t a = 0; a < r.axes.size(); ++a) {
    Figure f;
    f.width = 900;
    f.height = 520;
    Panel p{"Objective against " + r.axes[a].name, r.axes[a].name, "objective (eq. 16)", {}, {}, {}, {}, {}};
    for (std::size_t g = 0; g < r.gaits.size(); ++g) {
      Series mean{r.gaits[g] + " mean", {}, {}, colors[g % 6], false, true};
      Series best{r.gaits[g] + " best", {}, {}, colors[g % 6], true, true};
      for (const SensitivityCell& c : r.sensitivity[a][g]) {
        if (c.runs == 0) continue;
        mean.x.push_back(c.value);
        mean.y.push_back(c.mean);
        best.x.push_back(c.value);
        best.y.push_back(c.best);
      }
      p.series.push_back(mean);
      p.series.push_back(best);
    }
    f.panels.push_back(p);
    render(f, dir / "plots" / ("sensitivity_" + r.axes[a].name));
  }
  engine::write_file(dir / "report.md", search_report_markdown(r, title));
}

}  // namespace gaitsweep::reports
