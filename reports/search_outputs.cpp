#include "reports/search_outputs.hpp"

#include <fstream>
#include <set>
#include <stdexcept>

#include "engine/file_io.hpp"
#include "reports/candidates.hpp"
#include "reports/results_csv.hpp"
#include "reports/summary.hpp"
#include "reports/validation_summary.hpp"

namespace gaitsweep::reports {

SearchSummary write_search_outputs(const std::filesystem::path& dir, const engine::SearchOutputsSpec& spec) {
  const std::filesystem::path log = dir / "results.jsonl";
  write_results_csv(log, dir / "results.csv", spec.dimensions, spec.filter);
  SearchSummary summary = search_summary(log, spec.gaits, spec.filter);
  summary.score = spec.score;
  if (spec.replicated) {
    const std::vector<CandidateRow> rows = engine::candidate_table(log, spec.gaits, spec.score, spec.filter);
    write_candidates_csv(rows, dir / "candidates.csv", spec.dimensions);
    const std::vector<std::optional<CandidateRow>> best = engine::best_candidates(rows, spec.gaits.size());
    summary.replicated = true;
    summary.candidates = rows.size();
    std::vector<std::set<std::uint64_t>> points(spec.gaits.size());  // a halving point has a row per rung
    for (const CandidateRow& r : rows)
      if (r.gait_index < points.size()) points[r.gait_index].insert(r.candidate);
    for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
      summary.by_gait[g].candidates = points[g].size();
      summary.by_gait[g].best_candidate = best[g];
    }
  }
  if (spec.validation_confidence) {
    std::vector<std::optional<GaitValidation>> validation = validation_summaries(log, spec);
    summary.validated = true;
    for (std::size_t g = 0; g < spec.gaits.size(); ++g)
      summary.by_gait[g].validation = std::move(validation[g]);
  }
  engine::write_file(dir / "summary.json", to_json(summary).dump(2) + '\n');
  return summary;
}

}  // namespace gaitsweep::reports
