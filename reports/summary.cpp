#include "reports/summary.hpp"

#include <cstdio>
#include <map>

#include "engine/enum_names.hpp"

namespace gaitsweep::reports {
namespace {

// "g_c=0.05 h=0.26", by name.
std::string point_text(const std::vector<std::pair<std::string, nlohmann::json>>& point) {
  std::map<std::string, std::string> sorted;
  for (const auto& [k, v] : point) sorted.emplace(k, v.dump());
  std::string text;
  for (const auto& [k, v] : sorted) text += (text.empty() ? "" : " ") + k + "=" + v;
  return text;
}

}  // namespace

std::uint64_t SearchSummary::failed() const {
  std::uint64_t n = 0;
  for (const GaitSummary& g : by_gait) n += g.counts.failed;
  return n;
}

SearchSummary search_summary(const std::filesystem::path& log, const std::vector<std::string>& gaits,
                             const engine::RecordFilter& filter) {
  std::vector<engine::OutcomeCounts> tally(gaits.size());
  engine::BestPerGait best(gaits.size());
  SearchSummary s;
  engine::LogScan scan;
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (r.gait_index >= tally.size()) return;
        ++s.runs;
        tally[r.gait_index].add(r.result.status);
        best.offer(r);
      },
      &scan, filter);
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    GaitSummary& gs = s.by_gait.emplace_back();
    gs.gait = gaits[g];
    gs.counts = tally[g];
    gs.best = best.best(g);
  }
  s.rejected = scan.rejected;
  return s;
}

nlohmann::json to_json(const SearchSummary& s) {
  nlohmann::json by_gait = nlohmann::json::array();
  for (const GaitSummary& g : s.by_gait) {
    nlohmann::json j = {{"gait", g.gait},
                        {"runs", g.counts.runs},
                        {"finished", g.counts.finished},
                        {"fallen", g.counts.fallen},
                        {"failed", g.counts.failed},
                        {"best", g.best ? engine::to_json(*g.best) : nlohmann::json(nullptr)}};
    if (s.replicated) {
      j["candidates"] = g.candidates.value_or(0);
      j["best_candidate"] =
          g.best_candidate ? engine::to_json(*g.best_candidate, s.score) : nlohmann::json(nullptr);
    }
    if (s.validated) j["validation"] = g.validation ? to_json(*g.validation) : nlohmann::json(nullptr);
    by_gait.push_back(std::move(j));
  }
  nlohmann::json out = {{"runs", s.runs}, {"by_gait", by_gait}};
  if (s.replicated) out["candidates"] = s.candidates.value_or(0);
  if (!s.rejected.empty()) out["rejected"] = s.rejected;
  return out;
}

std::string search_table(const SearchSummary& s, const std::filesystem::path& dir) {
  std::string text;
  auto line = [&text](const char* format, auto... args) {
    char buf[2048];
    std::snprintf(buf, sizeof buf, format, args...);
    text += buf;
  };
  line("%llu runs in %s\n", static_cast<unsigned long long>(s.runs), dir.string().c_str());
  std::vector<std::string> gaits;
  std::vector<std::optional<GaitValidation>> validation;
  for (const GaitSummary& g : s.by_gait) {
    gaits.push_back(g.gait);
    validation.push_back(g.validation);
  }
  if (s.replicated) {
    line("%-18s %6s %10s %20s %6s %9s  best candidate (by %s of its replicates)\n", "gait", "runs",
         "candidates", "score +- std. error", "reps", "fell", std::string(engine::name_of(s.score)).c_str());
    for (const GaitSummary& g : s.by_gait) {
      if (!g.best_candidate) {
        line("%-18s %6llu  (no run)\n", g.gait.c_str(), static_cast<unsigned long long>(g.counts.runs));
        continue;
      }
      const engine::CandidateRow& b = *g.best_candidate;
      char score[48];
      std::snprintf(score, sizeof score, "%.2f +- %.2f", b.stats.score, b.stats.std_error);
      line("%-18s %6llu %10llu %20s %6llu %8.0f%%  %s\n", g.gait.c_str(),
           static_cast<unsigned long long>(g.counts.runs),
           static_cast<unsigned long long>(g.candidates.value_or(0)), score,
           static_cast<unsigned long long>(b.stats.runs), 100 * b.stats.fall_rate,
           point_text(b.point).c_str());
    }
    text += validation_text(gaits, validation);
    line("wrote %s, %s, %s, %s\n", (dir / "results.jsonl").string().c_str(),
         (dir / "results.csv").string().c_str(), (dir / "candidates.csv").string().c_str(),
         (dir / "summary.json").string().c_str());
    return text;
  }
  line("%-18s %6s %8s %6s %6s %10s %8s %7s  best parameters\n", "gait", "runs", "finished", "fallen",
       "failed", "objective", "v_base", "CoT");
  for (const GaitSummary& g : s.by_gait) {
    const std::optional<engine::RunRecord>& b = g.best;
    const std::string cot =
        b && b->result.cot ? std::to_string(*b->result.cot).substr(0, 5) : std::string("-");
    line("%-18s %6llu %8llu %6llu %6llu %10.2f %8.3f %7s  %s\n", g.gait.c_str(),
         static_cast<unsigned long long>(g.counts.runs), static_cast<unsigned long long>(g.counts.finished),
         static_cast<unsigned long long>(g.counts.fallen), static_cast<unsigned long long>(g.counts.failed),
         b ? b->result.objective : 0.0, b ? b->result.v_base : 0.0, cot.c_str(),
         b ? point_text(b->point).c_str() : "");
  }
  text += validation_text(gaits, validation);
  line("wrote %s, %s, %s\n", (dir / "results.jsonl").string().c_str(), (dir / "results.csv").string().c_str(),
       (dir / "summary.json").string().c_str());
  return text;
}

}  // namespace gaitsweep::reports
