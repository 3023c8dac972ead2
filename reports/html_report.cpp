#include "reports/html_report.hpp"

#include <algorithm>
#include <cmath>

#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/records/candidate_table.hpp"
#include "engine/records/run_record.hpp"
#include "reports/html_page.hpp"

namespace gaitsweep::reports {
namespace {

nlohmann::json point_object(const std::vector<std::pair<std::string, nlohmann::json>>& point) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : point) p[k] = v;
  return p;
}

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json html_report_data(const std::filesystem::path& log, const HtmlReportSpec& spec) {
  std::vector<engine::OutcomeCounts> outcomes(spec.gaits.size());
  nlohmann::json rows = nlohmann::json::array();
  // The best score so far, per gait, in the order the search ran its candidates: [run number, best].
  std::vector<nlohmann::json> convergence(spec.gaits.size(), nlohmann::json::array());
  std::vector<std::optional<double>> best(spec.gaits.size());
  std::uint64_t run_number = 0;
  (void)engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (r.gait_index >= spec.gaits.size()) return;
        ++run_number;
        outcomes[r.gait_index].add(r.result.status);
        const std::optional<double> objective = engine::ranking_objective(r);
        if (objective && (!best[r.gait_index] || *objective > *best[r.gait_index])) {
          best[r.gait_index] = objective;
          convergence[r.gait_index].push_back({run_number, *objective});
        }
        if (spec.replicated) return;
        rows.push_back({{"gait", r.gait},
                        {"id", r.index},
                        {"point", point_object(r.point)},
                        {"score", number_or_null(objective)},
                        {"status", std::string(engine::name_of(r.result.status))},
                        {"v_base", number_or_null(r.result.v_base)},
                        {"cot", number_or_null(r.result.cot)}});
      },
      nullptr, spec.filter);
  for (std::size_t g = 0; g < spec.gaits.size(); ++g)
    if (!convergence[g].empty()) convergence[g].push_back({run_number, *best[g]});  // carried to the end
  if (spec.replicated) {
    const std::vector<engine::CandidateRow> table =
        engine::candidate_table(log, spec.gaits, spec.score, spec.filter);
    for (std::size_t g = 0; g < spec.gaits.size(); ++g)
      for (const engine::CandidateRow& c : engine::ranked_candidates(table, g))
        rows.push_back({{"gait", c.gait},
                        {"id", c.candidate},
                        {"rung", number_or_null(c.rung)},
                        {"point", point_object(c.point)},
                        {"score", number_or_null(c.stats.score)},
                        {"mean", number_or_null(c.stats.mean)},
                        {"std_error", number_or_null(c.stats.std_error)},
                        {"runs", c.stats.runs},
                        {"fall_rate", number_or_null(c.stats.fall_rate)},
                        {"v_base", number_or_null(c.v_base_mean)},
                        {"cot", number_or_null(c.cot_mean)}});
  }
  nlohmann::json answers = nlohmann::json::array();
  for (std::size_t g = 0; g < spec.validation.size() && g < spec.gaits.size(); ++g) {
    if (!spec.validation[g]) continue;
    const GaitValidation& v = *spec.validation[g];
    nlohmann::json claim = to_json(v)["claim"];
    nlohmann::json a = {
        {"gait", spec.gaits[g]},     {"label", v.recommended.label},      {"verdict", v.verdict},
        {"claim", std::move(claim)}, {"bounds", nlohmann::json::array()}, {"undecided", nullptr}};
    for (const BoundFinding& b : v.bounds) a["bounds"].push_back(bound_text(b));
    if (v.runner_up) a["undecided"] = v.runner_up->contender.label;
    answers.push_back(std::move(a));
  }
  const std::size_t total_rows = rows.size();
  if (rows.size() > spec.max_rows) {  // keep the best; the page says how many there were
    std::stable_sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
      const double sa = a["score"].is_number() ? a["score"].get<double>() : -1e300;
      const double sb = b["score"].is_number() ? b["score"].get<double>() : -1e300;
      return sa > sb;
    });
    rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(spec.max_rows), rows.end());
  }
  nlohmann::json out_outcomes = nlohmann::json::array();
  for (std::size_t g = 0; g < spec.gaits.size(); ++g)
    out_outcomes.push_back({{"gait", spec.gaits[g]},
                            {"runs", outcomes[g].runs},
                            {"finished", outcomes[g].finished},
                            {"fallen", outcomes[g].fallen},
                            {"failed", outcomes[g].failed},
                            {"best", number_or_null(best[g])}});
  return {{"title", spec.title},
          {"gaits", spec.gaits},
          {"dimensions", spec.dimensions},
          {"replicated", spec.replicated},
          {"score", std::string(engine::name_of(spec.score))},
          {"outcomes", out_outcomes},
          {"rows", rows},
          {"total_rows", total_rows},
          {"convergence", convergence},
          {"answers", answers}};
}

std::size_t write_html_report(const std::filesystem::path& dir, const HtmlReportSpec& spec) {
  const nlohmann::json data = html_report_data(dir / "results.jsonl", spec);
  engine::write_file(dir / "report.html", html_page(PageKind::report, spec.title, data));
  return data["rows"].size();
}

}  // namespace gaitsweep::reports
