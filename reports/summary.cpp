#include "reports/summary.hpp"

#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"

namespace gaitsweep::reports {

nlohmann::json search_summary(const std::filesystem::path& log, const std::vector<std::string>& gaits,
                              const engine::RecordFilter& filter) {
  std::vector<engine::OutcomeCounts> tally(gaits.size());
  engine::BestPerGait best(gaits.size());
  std::uint64_t total = 0;
  engine::LogScan scan;
  engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& r) {
        if (r.gait_index >= tally.size()) return;
        ++total;
        tally[r.gait_index].add(r.result.status);
        best.offer(r);
      },
      &scan, filter);
  nlohmann::json by_gait = nlohmann::json::array();
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    const engine::OutcomeCounts& t = tally[g];
    by_gait.push_back({{"gait", gaits[g]},
                       {"runs", t.runs},
                       {"finished", t.finished},
                       {"fallen", t.fallen},
                       {"failed", t.failed},
                       {"best", best.best(g) ? engine::to_json(*best.best(g)) : nlohmann::json(nullptr)}});
  }
  nlohmann::json out = {{"runs", total}, {"by_gait", by_gait}};
  if (!scan.rejected.empty()) out["rejected"] = scan.rejected;
  return out;
}

}  // namespace gaitsweep::reports
