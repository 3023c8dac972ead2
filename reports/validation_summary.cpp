#include "reports/validation_summary.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "engine/records/candidate_table.hpp"
#include "engine/records/validation.hpp"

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
    const engine::ValidationVerdict v = engine::validation_verdict(c, confidence);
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
    out[g] = std::move(j);
  }
  return out;
}

std::string validation_markdown(const std::vector<std::string>& gaits,
                                const std::vector<nlohmann::json>& summaries) {
  std::ostringstream md;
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
  return md.str();
}

}  // namespace gaitsweep::reports
