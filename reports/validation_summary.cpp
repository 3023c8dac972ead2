#include "reports/validation_summary.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "engine/records/candidate_table.hpp"
#include "engine/records/validation.hpp"
#include "reports/range_bounds.hpp"

namespace gaitsweep::reports {
namespace {

nlohmann::json interval_json(const engine::MeanInterval& m) {
  return {{"runs", m.n}, {"mean", m.mean}, {"std_error", m.std_error}, {"ci", {m.low, m.high}}};
}

std::string fixed(double v, const char* format = "%.1f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string interval_text(const nlohmann::json& j) {
  return fixed(j["mean"].get<double>()) + " ± " + fixed(j["std_error"].get<double>()) + " [" +
         fixed(j["ci"][0].get<double>()) + ", " + fixed(j["ci"][1].get<double>()) + "]";
}

}  // namespace

std::vector<nlohmann::json> validation_summaries(const std::filesystem::path& log,
                                                 const engine::SearchOutputsSpec& spec) {
  const std::size_t gaits = spec.gaits.size();
  std::vector<nlohmann::json> out(gaits, nlohmann::json(nullptr));
  if (!spec.validation_confidence) return out;
  const double confidence = *spec.validation_confidence;
  engine::ValidationRules rules = spec.validation_rules;
  rules.confidence = confidence;
  std::vector<engine::RunRecord> fresh;
  engine::CandidateAccumulator searched(spec.gaits);
  std::map<std::pair<std::size_t, std::uint64_t>, nlohmann::json> points;
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (!engine::is_validation_run(r)) {
          searched.add(r);
          return;
        }
        nlohmann::json& p = points[{r.gait_index, r.candidate}];
        if (p.is_null()) {
          p = nlohmann::json::object();
          for (const auto& [k, v] : r.point) p[k] = v;
        }
        fresh.push_back(r);
      },
      nullptr, spec.filter);
  std::map<std::pair<std::size_t, std::uint64_t>, engine::CandidateRow> search_rows;
  for (const engine::CandidateRow& row : searched.rows(spec.score)) {
    const auto key = std::make_pair(row.gait_index, row.candidate);
    const auto it = search_rows.find(key);
    if (it == search_rows.end() || engine::ranks_before(row, it->second)) search_rows[key] = row;
  }
  const std::vector<std::vector<engine::Contender>> contenders = engine::validation_contenders(fresh, gaits);
  for (std::size_t g = 0; g < gaits; ++g) {
    const std::vector<engine::Contender>& c = contenders[g];
    if (c.empty()) continue;
    const engine::ValidationVerdict v = engine::validation_verdict(c, rules);
    auto contender_json = [&](std::size_t i) {
      const engine::Contender& x = c[i];
      nlohmann::json j = interval_json(engine::mean_interval(x.objectives, confidence));
      j["incumbent"] = x.incumbent;
      j["candidate"] = x.incumbent ? nlohmann::json(nullptr) : nlohmann::json(x.point);
      j["label"] =
          x.incumbent ? spec.incumbents.at(g) + " (incumbent)" : "candidate " + std::to_string(x.point);
      j["point"] = points[{g, x.point}];
      j["fall_rate"] = x.objectives.empty()
                           ? 0.0
                           : static_cast<double>(x.falls) / static_cast<double>(x.objectives.size());
      const auto it = search_rows.find({g, x.point});
      j["search"] = it == search_rows.end() ? nlohmann::json(nullptr)
                                            : nlohmann::json{{"score", it->second.stats.score},
                                                             {"runs", it->second.stats.runs},
                                                             {"mean", it->second.stats.mean},
                                                             {"std_error", it->second.stats.std_error}};
      return j;
    };
    nlohmann::json j = {{"fresh_replicates", v.replicates},
                        {"confidence", confidence},
                        {"preset_stands", v.preset_stands},
                        {"recommended", contender_json(v.recommended)}};
    j["verdict"] = !v.incumbent      ? "no incumbent"
                   : v.preset_stands ? "the preset stands"
                   : c[*v.incumbent].objectives.size() < v.replicates
                       ? "better than the preset (eliminated on paired replicates)"
                       : "better than the preset on paired replicates";
    j["incumbent"] = v.incumbent ? contender_json(*v.incumbent) : nlohmann::json(nullptr);
    j["difference"] = v.versus_incumbent ? interval_json(*v.versus_incumbent) : nlohmann::json(nullptr);
    j["indistinguishable"] = nlohmann::json::array();
    for (std::size_t i : v.indistinguishable) j["indistinguishable"].push_back(contender_json(i));
    j["contenders"] = nlohmann::json::array();
    for (std::size_t i = 0; i < c.size(); ++i) j["contenders"].push_back(contender_json(i));
    // Decided: no contender still racing could be told from the answer. Otherwise the closest one, the
    // estimated difference, and about how many replicates would separate them.
    j["decided"] = !v.runner_up.has_value() && spec.finished;
    j["partial"] = !spec.finished;
    if (!spec.finished)
      j["verdict"] = "partial: the validation was interrupted after " + std::to_string(v.replicates) +
                     " fresh replicates, so no verdict yet (the leader so far is shown); run the search's "
                     "command again to finish it";
    if (v.runner_up) {
      nlohmann::json u = contender_json(*v.runner_up);
      u["difference"] = interval_json(*v.versus_runner_up);
      u["replicates_to_decide"] =
          v.replicates_to_decide ? nlohmann::json(*v.replicates_to_decide) : nlohmann::json(nullptr);
      j["runner_up"] = std::move(u);
    } else {
      j["runner_up"] = nullptr;
    }
    // The claim: the hold-out's mean when the stage ran one (replicates the choice never saw).
    j["holdout"] = v.holdout ? interval_json(*v.holdout) : nlohmann::json(nullptr);
    j["holdout_difference"] =
        v.holdout_versus_incumbent ? interval_json(*v.holdout_versus_incumbent) : nlohmann::json(nullptr);
    j["claim"] = v.holdout ? interval_json(*v.holdout) : interval_json(v.best);
    j["claim"]["from"] = v.holdout ? "holdout" : "race";
    std::vector<nlohmann::json> best = {points[{g, c[v.recommended].point}]};
    for (std::size_t i : v.indistinguishable) best.push_back(points[{g, c[i].point}]);
    j["bounds"] = nlohmann::json::array();
    for (const BoundFinding& f : bound_findings(spec.ranges, best)) j["bounds"].push_back(to_json(f));
    out[g] = std::move(j);
  }
  return out;
}

std::string validation_markdown(const std::vector<std::string>& gaits,
                                const std::vector<nlohmann::json>& summaries) {
  std::ostringstream md, holdout_rows, notes;
  bool any = false;
  for (std::size_t g = 0; g < gaits.size() && g < summaries.size(); ++g) {
    const nlohmann::json& s = summaries[g];
    if (s.is_null()) continue;
    if (!any)
      md << "| gait | recommended | validated mean ± s.e. [CI] on N fresh replicates | search-time score "
            "(runs) | "
            "incumbent | "
            "difference to the incumbent [CI] | verdict | indistinguishable |\n"
            "|---|---|---:|---:|---:|---:|---|---|\n";
    if (s.contains("holdout") && !s["holdout"].is_null())
      holdout_rows << "| " << gaits[g] << " | " << interval_text(s["holdout"]) << " on "
                   << s["holdout"]["runs"].get<std::uint64_t>() << " | "
                   << (s["holdout_difference"].is_null() ? "—" : interval_text(s["holdout_difference"]))
                   << " |\n";
    if (s.contains("runner_up") && !s["runner_up"].is_null()) {
      const nlohmann::json& u = s["runner_up"];
      notes << "- " << gaits[g] << ": undecided against " << u["label"].get<std::string>() << " after "
            << s["fresh_replicates"].get<std::uint64_t>() << " replicates; estimated difference "
            << interval_text(u["difference"]);
      if (!u["replicates_to_decide"].is_null())
        notes << "; about " << u["replicates_to_decide"].get<std::uint64_t>()
              << " replicates would separate them";
      notes << "\n";
    }
    if (s.contains("bounds"))
      for (const nlohmann::json& b : s["bounds"])
        notes << "- " << gaits[g] << ": " << b["text"].get<std::string>() << "\n";
    any = true;
    const nlohmann::json& r = s["recommended"];
    const std::string searched = r["search"].is_null()
                                     ? "—"
                                     : fixed(r["search"]["score"].get<double>()) + " (" +
                                           std::to_string(r["search"]["runs"].get<std::uint64_t>()) + ")";
    std::string others;
    for (const nlohmann::json& i : s["indistinguishable"])
      others += (others.empty() ? "" : ", ") + i["label"].get<std::string>();
    md << "| " << gaits[g] << " | " << r["label"].get<std::string>() << " | " << interval_text(r) << " on "
       << r["runs"].get<std::uint64_t>() << " | " << searched << " | "
       << (s["incumbent"].is_null() ? "—" : interval_text(s["incumbent"])) << " | "
       << (s["difference"].is_null() ? "—" : interval_text(s["difference"])) << " | "
       << s["verdict"].get<std::string>() << " | " << (others.empty() ? "none" : others) << " |\n";
  }
  if (!holdout_rows.str().empty())
    md << "\nThe claims, on hold-out replicates that the choice did not see:\n\n"
          "| gait | hold-out mean ± s.e. [CI] on N | paired difference to the incumbent [CI] |\n"
          "|---|---:|---:|\n"
       << holdout_rows.str();
  if (!notes.str().empty()) md << "\n" << notes.str();
  return md.str();
}

}  // namespace gaitsweep::reports
