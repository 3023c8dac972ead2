#include "engine/records/candidate_table.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>
#include <tuple>

#include "engine/enum_names.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "engine/records/validation.hpp"

namespace gaitsweep::engine {

void CandidateAccumulator::add(const RunRecord& r) {
  if (r.gait_index >= gaits_.size() || is_validation_run(r)) return;
  Acc& a = acc_[{r.gait_index, r.candidate, r.rung.value_or(-1.0)}];
  if (a.objectives.empty()) {
    a.row.gait_index = r.gait_index;
    a.row.gait = gaits_[r.gait_index];
    a.row.candidate = r.candidate;
    a.row.rung = r.rung;
    a.row.point = r.point;
  }
  a.objectives.push_back(replicate_objective(r));
  a.fell.push_back(replicate_fell(r));
  a.v_sum += r.result.v_base;
  if (r.result.cot) {
    a.cot_sum += *r.result.cot;
    ++a.cot_n;
  }
}

std::vector<CandidateRow> CandidateAccumulator::rows(ScoreKind score) const {
  std::vector<CandidateRow> rows;
  for (const auto& [key, a] : acc_) {
    CandidateRow row = a.row;
    row.stats = replicate_stats(a.objectives, a.fell, score);
    row.v_base_mean = a.v_sum / static_cast<double>(a.objectives.size());
    if (a.cot_n > 0) row.cot_mean = a.cot_sum / a.cot_n;
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<CandidateRow> candidate_table(const std::filesystem::path& log,
                                          const std::vector<std::string>& gaits, ScoreKind score,
                                          const RecordFilter& filter) {
  CandidateAccumulator acc(gaits);
  for_each_record_sorted(
      log, [&](const RunRecord& r) { acc.add(r); }, nullptr, filter);
  return acc.rows(score);
}

bool ranks_before(const CandidateRow& a, const CandidateRow& b) {
  const double ra = a.rung.value_or(1e300), rb = b.rung.value_or(1e300);
  if (ra != rb) return ra > rb;
  if (a.stats.runs != b.stats.runs) return a.stats.runs > b.stats.runs;
  if (a.stats.score != b.stats.score) return a.stats.score > b.stats.score;
  return a.candidate < b.candidate;
}

std::vector<std::optional<CandidateRow>> best_candidates(const std::vector<CandidateRow>& rows,
                                                         std::size_t gaits) {
  std::vector<std::optional<CandidateRow>> best(gaits);
  for (const CandidateRow& r : rows)
    if (r.gait_index < gaits && (!best[r.gait_index] || ranks_before(r, *best[r.gait_index])))
      best[r.gait_index] = r;
  return best;
}

nlohmann::json to_json(const CandidateRow& c, ScoreKind score) {
  nlohmann::json point = nlohmann::json::object();
  for (const auto& [k, v] : c.point) point[k] = v;
  const ReplicateStats& s = c.stats;
  nlohmann::json j = {{"gait", c.gait},
                      {"candidate", c.candidate},
                      {"point", point},
                      {"runs", s.runs},
                      {"mean", s.mean},
                      {"std_dev", s.std_dev},
                      {"std_error", s.std_error},
                      {"median", s.median},
                      {"cvar", s.cvar},
                      {"min", s.min},
                      {"max", s.max},
                      {"fall_rate", s.fall_rate},
                      {"score", s.score},
                      {"score_kind", std::string(name_of(score))},
                      {"v_base_mean", c.v_base_mean}};
  j["cot_mean"] = c.cot_mean ? nlohmann::json(*c.cot_mean) : nlohmann::json(nullptr);
  j["rung"] = c.rung ? nlohmann::json(*c.rung) : nlohmann::json(nullptr);
  return j;
}

std::vector<CandidateRow> ranked_candidates(const std::vector<CandidateRow>& rows, std::size_t gait) {
  std::vector<CandidateRow> out;
  for (const CandidateRow& c : rows)
    if (c.gait_index == gait) out.push_back(c);
  std::sort(out.begin(), out.end(), ranks_before);
  return out;
}

}  // namespace gaitsweep::engine
