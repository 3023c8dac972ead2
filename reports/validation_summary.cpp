#include "reports/validation_summary.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "engine/records/candidate_table.hpp"
#include "engine/records/validation.hpp"
#include "reports/range_bounds.hpp"

namespace gaitsweep::reports {
namespace {

// "1 of 24 ended by a fall, a fall weighed at 7.7 %": how a claim weighed the falls (ClaimFalls).
std::string falls_text(const engine::ClaimFalls& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu of %zu ended by a fall, a fall weighed at %.1f %%", f.ended, f.runs,
                100 * f.weight);
  return buf;
}

nlohmann::json interval_json(const engine::MeanInterval& m) {
  return {{"runs", m.n}, {"mean", m.mean}, {"std_error", m.std_error}, {"ci", {m.low, m.high}}};
}

std::string fixed(double v, const char* format = "%.1f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

nlohmann::json point_json(const PointValues& point) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : point) p[k] = v;
  return p;
}

nlohmann::json to_json(const ContenderSummary& c) {
  nlohmann::json j = interval_json(c.fresh);
  j["incumbent"] = c.incumbent;
  j["candidate"] = c.incumbent ? nlohmann::json(nullptr) : nlohmann::json(c.candidate);
  j["label"] = c.label;
  j["point"] = point_json(c.point);
  j["fall_rate"] = c.fall_rate;
  j["search"] = c.search ? nlohmann::json{{"score", c.search->score},
                                          {"runs", c.search->runs},
                                          {"mean", c.search->mean},
                                          {"std_error", c.search->std_error}}
                         : nlohmann::json(nullptr);
  return j;
}

std::string labels(const std::vector<ContenderSummary>& c) {
  std::string text;
  for (const ContenderSummary& x : c) text += (text.empty() ? "" : ", ") + x.label;
  return text.empty() ? "none" : text;
}

}  // namespace

std::string interval_text(const engine::MeanInterval& m, const char* plus_minus) {
  return fixed(m.mean) + " " + plus_minus + " " + fixed(m.std_error) + " [" + fixed(m.low) + ", " +
         fixed(m.high) + "]";
}

std::vector<std::optional<GaitValidation>> validation_summaries(const std::filesystem::path& log,
                                                                const engine::SearchOutputsSpec& spec) {
  const std::size_t gaits = spec.gaits.size();
  std::vector<std::optional<GaitValidation>> out(gaits);
  if (!spec.validation_confidence) return out;
  const double confidence = *spec.validation_confidence;
  engine::ValidationRules rules = spec.validation_rules;
  rules.confidence = confidence;
  std::vector<engine::RunRecord> fresh;
  engine::CandidateAccumulator searched(spec.gaits);
  std::map<std::pair<std::size_t, std::uint64_t>, PointValues> points;
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (!engine::is_validation_run(r)) {
          searched.add(r);
          return;
        }
        points.try_emplace({r.gait_index, r.candidate}, r.point);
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
    auto contender = [&](std::size_t i) {
      const engine::Contender& x = c[i];
      ContenderSummary s;
      s.fresh = engine::mean_interval(x.objectives, confidence);
      s.incumbent = x.incumbent;
      s.candidate = x.point;
      s.label = x.incumbent ? spec.incumbents.at(g) + " (incumbent)" : "candidate " + std::to_string(x.point);
      s.point = points[{g, x.point}];
      s.fall_rate = x.objectives.empty()
                        ? 0.0
                        : static_cast<double>(x.falls) / static_cast<double>(x.objectives.size());
      if (const auto it = search_rows.find({g, x.point}); it != search_rows.end())
        s.search = SearchScore{.score = it->second.stats.score,
                               .mean = it->second.stats.mean,
                               .std_error = it->second.stats.std_error,
                               .runs = it->second.stats.runs};
      return s;
    };
    GaitValidation s;
    s.fresh_replicates = v.replicates;
    s.confidence = confidence;
    s.preset_stands = v.preset_stands;
    s.recommended = contender(v.recommended);
    s.verdict = !v.incumbent      ? "no incumbent"
                : v.preset_stands ? "the preset stands"
                : c[*v.incumbent].objectives.size() < v.replicates
                    ? "better than the preset (eliminated on paired replicates)"
                    : "better than the preset on paired replicates";
    if (v.incumbent) s.incumbent = contender(*v.incumbent);
    s.difference = v.versus_incumbent;
    for (std::size_t i : v.indistinguishable) s.indistinguishable.push_back(contender(i));
    for (std::size_t i = 0; i < c.size(); ++i) s.contenders.push_back(contender(i));
    // Decided: no contender still racing could be told from the answer. Otherwise the closest one, the
    // estimated difference, and about how many replicates would separate them.
    s.decided = !v.runner_up.has_value() && spec.finished;
    s.partial = !spec.finished;
    if (!spec.finished)
      s.verdict = "partial: the validation was interrupted after " + std::to_string(v.replicates) +
                  " fresh replicates, so no verdict yet (the leader so far is shown); run the search's "
                  "command again to finish it";
    if (v.runner_up)
      s.runner_up = RunnerUp{.contender = contender(*v.runner_up),
                             .difference = *v.versus_runner_up,
                             .replicates_to_decide = v.replicates_to_decide};
    // The claim: the hold-out's mean when the stage ran one (replicates the choice never saw).
    s.holdout = v.holdout;
    s.holdout_difference = v.holdout_versus_incumbent;
    s.claim_falls = v.holdout_falls;
    s.claim_from_holdout = v.holdout.has_value();
    std::vector<nlohmann::json> best = {point_json(points[{g, c[v.recommended].point}])};
    for (std::size_t i : v.indistinguishable) best.push_back(point_json(points[{g, c[i].point}]));
    s.bounds = bound_findings(spec.ranges, best);
    out[g] = std::move(s);
  }
  return out;
}

nlohmann::json to_json(const GaitValidation& v) {
  auto interval_or_null = [](const std::optional<engine::MeanInterval>& m) {
    return m ? interval_json(*m) : nlohmann::json(nullptr);
  };
  nlohmann::json j = {{"fresh_replicates", v.fresh_replicates},
                      {"confidence", v.confidence},
                      {"preset_stands", v.preset_stands},
                      {"recommended", to_json(v.recommended)},
                      {"verdict", v.verdict},
                      {"incumbent", v.incumbent ? to_json(*v.incumbent) : nlohmann::json(nullptr)},
                      {"difference", interval_or_null(v.difference)},
                      {"indistinguishable", nlohmann::json::array()},
                      {"contenders", nlohmann::json::array()},
                      {"decided", v.decided},
                      {"partial", v.partial},
                      {"runner_up", nullptr},
                      {"holdout", interval_or_null(v.holdout)},
                      {"holdout_difference", interval_or_null(v.holdout_difference)},
                      {"claim", interval_json(v.claim())},
                      {"bounds", nlohmann::json::array()}};
  for (const ContenderSummary& c : v.indistinguishable) j["indistinguishable"].push_back(to_json(c));
  for (const ContenderSummary& c : v.contenders) j["contenders"].push_back(to_json(c));
  if (v.runner_up) {
    j["runner_up"] = to_json(v.runner_up->contender);
    j["runner_up"]["difference"] = interval_json(v.runner_up->difference);
    j["runner_up"]["replicates_to_decide"] = v.runner_up->replicates_to_decide
                                                 ? nlohmann::json(*v.runner_up->replicates_to_decide)
                                                 : nlohmann::json(nullptr);
  }
  j["claim"]["from"] = v.claim_from_holdout ? "holdout" : "race";
  j["claim"]["falls"] = v.claim_falls ? nlohmann::json{{"ended", v.claim_falls->ended},
                                                       {"runs", v.claim_falls->runs},
                                                       {"weight", v.claim_falls->weight},
                                                       {"fall_mean", v.claim_falls->fall_mean}}
                                      : nlohmann::json(nullptr);
  for (const BoundFinding& f : v.bounds) j["bounds"].push_back(to_json(f));
  return j;
}

std::string validation_markdown(const std::vector<std::string>& gaits,
                                const std::vector<std::optional<GaitValidation>>& summaries) {
  std::ostringstream md, holdout_rows, notes;
  bool any = false;
  for (std::size_t g = 0; g < gaits.size() && g < summaries.size(); ++g) {
    if (!summaries[g]) continue;
    const GaitValidation& s = *summaries[g];
    if (!any)
      md << "| gait | recommended | validated mean ± s.e. [CI] on N fresh replicates | search-time score "
            "(runs) | "
            "incumbent | "
            "difference to the incumbent [CI] | verdict | indistinguishable |\n"
            "|---|---|---:|---:|---:|---:|---|---|\n";
    if (s.holdout)
      holdout_rows << "| " << gaits[g] << " | " << interval_text(*s.holdout) << " on " << s.holdout->n
                   << (s.claim_falls ? " (" + falls_text(*s.claim_falls) + ")" : std::string()) << " | "
                   << (s.holdout_difference ? interval_text(*s.holdout_difference) : "—") << " |\n";
    if (s.runner_up) {
      notes << "- " << gaits[g] << ": undecided against " << s.runner_up->contender.label << " after "
            << s.fresh_replicates << " replicates; estimated difference "
            << interval_text(s.runner_up->difference);
      if (s.runner_up->replicates_to_decide)
        notes << "; about " << *s.runner_up->replicates_to_decide << " replicates would separate them";
      notes << "\n";
    }
    for (const BoundFinding& b : s.bounds) notes << "- " << gaits[g] << ": " << bound_text(b) << "\n";
    any = true;
    const ContenderSummary& r = s.recommended;
    const std::string searched =
        r.search ? fixed(r.search->score) + " (" + std::to_string(r.search->runs) + ")" : "—";
    md << "| " << gaits[g] << " | " << r.label << " | " << interval_text(r.fresh) << " on " << r.fresh.n
       << " | " << searched << " | " << (s.incumbent ? interval_text(s.incumbent->fresh) : "—") << " | "
       << (s.difference ? interval_text(*s.difference) : "—") << " | " << s.verdict << " | "
       << labels(s.indistinguishable) << " |\n";
  }
  if (!holdout_rows.str().empty())
    md << "\nThe claims, on hold-out replicates that the choice did not see (the runs a fall ended weighed "
          "at "
          "(k + 1) / (n + 2) for k of n: a hold-out without a fall does not claim a point never falls):\n\n"
          "| gait | claim ± s.e. [CI] on N hold-out runs | paired difference to the incumbent [CI] |\n"
          "|---|---:|---:|\n"
       << holdout_rows.str();
  if (!notes.str().empty()) md << "\n" << notes.str();
  return md.str();
}

std::string validation_text(const std::vector<std::string>& gaits,
                            const std::vector<std::optional<GaitValidation>>& summaries) {
  std::string text;
  auto line = [&text](const char* format, auto... args) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, format, args...);
    text += buf;
  };
  for (std::size_t g = 0; g < gaits.size() && g < summaries.size(); ++g) {
    if (!summaries[g]) continue;
    const GaitValidation& v = *summaries[g];
    const ContenderSummary& r = v.recommended;
    if (text.empty())
      line(
          "\nvalidated on fresh replicates (CPG starts no search run used), mean +- std. error "
          "[%.0f %% interval]:\n",
          100 * v.confidence);
    std::string searched;
    if (r.search) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "; search-time score %.1f on %llu run(s)", r.search->score,
                    static_cast<unsigned long long>(r.search->runs));
      searched = buf;
    }
    line("%-18s %s: %s, validated on %llu fresh replicates%s\n", gaits[g].c_str(), r.label.c_str(),
         interval_text(r.fresh, "+-").c_str(), static_cast<unsigned long long>(r.fresh.n), searched.c_str());
    if (v.incumbent && !r.incumbent && v.difference)
      line("%-18s   vs %s: %s on %llu; paired difference %s on %llu\n", "", v.incumbent->label.c_str(),
           interval_text(v.incumbent->fresh, "+-").c_str(),
           static_cast<unsigned long long>(v.incumbent->fresh.n), interval_text(*v.difference, "+-").c_str(),
           static_cast<unsigned long long>(v.difference->n));
    line("%-18s   %s; indistinguishable from it: %s\n", "", v.verdict.c_str(),
         labels(v.indistinguishable).c_str());
    if (v.holdout) {
      line("%-18s   claimed on %llu hold-out replicates the choice did not see: %s", "",
           static_cast<unsigned long long>(v.holdout->n), interval_text(*v.holdout, "+-").c_str());
      if (v.holdout_difference)
        line("; paired difference to the incumbent %s", interval_text(*v.holdout_difference, "+-").c_str());
      if (v.claim_falls) line("; %s", falls_text(*v.claim_falls).c_str());
      text += "\n";
    }
    if (v.runner_up) {
      line("%-18s   undecided against %s: estimated difference %s", "", v.runner_up->contender.label.c_str(),
           interval_text(v.runner_up->difference, "+-").c_str());
      if (v.runner_up->replicates_to_decide)
        line("; about %llu replicates would separate them",
             static_cast<unsigned long long>(*v.runner_up->replicates_to_decide));
      text += "\n";
    }
    for (const BoundFinding& b : v.bounds) line("%-18s   %s\n", "", bound_text(b).c_str());
  }
  return text;
}

}  // namespace gaitsweep::reports
