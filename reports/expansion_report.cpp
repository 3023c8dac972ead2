#include "reports/expansion_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "engine/records/results_log.hpp"

namespace gaitsweep::reports {
namespace {

struct Answer {
  engine::Contender runs;
  nlohmann::json point;
};

// Each gait's validated answer in a folder's log.
std::vector<std::optional<Answer>> answers(const std::filesystem::path& log,
                                           const engine::SearchOutputsSpec& spec) {
  std::vector<std::optional<Answer>> out(spec.gaits.size());
  if (!spec.validation_confidence) return out;
  std::vector<engine::RunRecord> fresh;
  std::map<std::pair<std::size_t, std::uint64_t>, nlohmann::json> points;
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (!engine::is_validation_run(r)) return;
        nlohmann::json& p = points[{r.gait_index, r.candidate}];
        if (p.is_null()) {
          p = nlohmann::json::object();
          for (const auto& [k, v] : r.point) p[k] = v;
        }
        fresh.push_back(r);
      },
      nullptr, spec.filter);
  const auto contenders = engine::validation_contenders(fresh, spec.gaits.size());
  engine::ValidationRules rules = spec.validation_rules;
  rules.confidence = *spec.validation_confidence;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    if (contenders[g].empty()) continue;
    const engine::ValidationVerdict v = engine::validation_verdict(contenders[g], rules);
    out[g] = Answer{contenders[g][v.recommended], points[{g, contenders[g][v.recommended].point}]};
  }
  return out;
}

bool outside(const nlohmann::json& point, const std::vector<engine::DimensionRange>& ranges) {
  for (const engine::DimensionRange& r : ranges)
    if (point.contains(r.name) && point[r.name].is_number()) {
      const double v = point[r.name].get<double>(), near = 1e-9 * std::max(1.0, std::abs(r.high - r.low));
      if (v < r.low - near || v > r.high + near) return true;
    }
  return false;
}

std::string interval(const engine::MeanInterval& m) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f ± %.1f [%.1f, %.1f]", m.mean, m.std_error, m.low, m.high);
  return buf;
}

}  // namespace

std::vector<ExpansionRow> compare_expansion(const std::filesystem::path& inside_log,
                                            const engine::SearchOutputsSpec& inside,
                                            const std::filesystem::path& grown_log,
                                            const engine::SearchOutputsSpec& grown) {
  const auto a = answers(inside_log, inside), b = answers(grown_log, grown);
  const double confidence = inside.validation_confidence.value_or(0.95);
  std::vector<ExpansionRow> rows;
  for (std::size_t g = 0; g < inside.gaits.size() && g < b.size(); ++g) {
    if (!a[g] || !b[g]) continue;
    ExpansionRow row;
    row.gait = inside.gaits[g];
    row.inside_point = a[g]->point;
    row.grown_point = b[g]->point;
    row.outside = outside(row.grown_point, inside.ranges);
    const bool holdout = !a[g]->runs.holdout.empty() && !b[g]->runs.holdout.empty();
    row.replicates = holdout ? "hold-out" : "fresh";
    const std::vector<double>& x = holdout ? a[g]->runs.holdout : a[g]->runs.objectives;
    const std::vector<double>& y = holdout ? b[g]->runs.holdout : b[g]->runs.objectives;
    const std::size_t n = std::min(x.size(), y.size());
    row.inside = engine::mean_interval(std::vector<double>(x.begin(), x.begin() + n), confidence);
    row.grown = engine::mean_interval(std::vector<double>(y.begin(), y.begin() + n), confidence);
    row.difference = engine::paired_difference(y, x, confidence);
    if (row.difference.high < 0)
      row.verdict = std::string("the best inside the ranges beats the grown search's answer") +
                    (row.outside ? "" : " (which lies inside them too)") + " on paired replicates";
    else if (!row.outside)
      row.verdict = "the grown search's answer lies inside the original ranges: nothing past them did better";
    else if (row.difference.low > 0)
      row.verdict = "a point outside the original ranges beats the best inside them on paired replicates";
    else
      row.verdict = "undecided: the best outside the ranges cannot be told from the best inside on " +
                    std::to_string(n) + " paired replicates";
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json to_json(const std::vector<ExpansionRow>& rows) {
  auto mi = [](const engine::MeanInterval& m) {
    return nlohmann::json{
        {"runs", m.n}, {"mean", m.mean}, {"std_error", m.std_error}, {"ci", {m.low, m.high}}};
  };
  nlohmann::json out = nlohmann::json::array();
  for (const ExpansionRow& r : rows)
    out.push_back(
        {{"gait", r.gait},
         {"inside", {{"point", r.inside_point}, {"score", mi(r.inside)}}},
         {"grown",
          {{"point", r.grown_point}, {"score", mi(r.grown)}, {"outside_original_ranges", r.outside}}},
         {"replicates", r.replicates},
         {"difference", mi(r.difference)},
         {"verdict", r.verdict}});
  return out;
}

std::string expansion_markdown(const std::vector<ExpansionRow>& rows) {
  std::ostringstream md;
  if (rows.empty()) return "";
  md << "| gait | best inside the ranges | best of the grown ranges | outside? | grown - inside, paired [CI] "
        "| "
        "verdict |\n|---|---|---|---|---:|---|\n";
  auto point = [](const nlohmann::json& p) {
    std::string t;
    for (const auto& [k, v] : p.items()) t += (t.empty() ? "" : " ") + k + "=" + v.dump();
    return t;
  };
  for (const ExpansionRow& r : rows)
    md << "| " << r.gait << " | " << interval(r.inside) << " (" << point(r.inside_point) << ") | "
       << interval(r.grown) << " (" << point(r.grown_point) << ") | " << (r.outside ? "yes" : "no") << " | "
       << interval(r.difference) << " on " << r.difference.n << " " << r.replicates << " | " << r.verdict
       << " |\n";
  return md.str();
}

}  // namespace gaitsweep::reports
