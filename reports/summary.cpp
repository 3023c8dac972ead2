#include "reports/summary.hpp"

#include <fstream>
#include <stdexcept>

#include "reports/sorted_results.hpp"

namespace gaitsweep::reports {

nlohmann::json search_summary(const std::filesystem::path& log, const std::vector<std::string>& gaits) {
  struct Tally {
    std::uint64_t runs = 0, finished = 0, fallen = 0, failed = 0;
    nlohmann::json best;
  };
  std::vector<Tally> tally(gaits.size());
  std::uint64_t total = 0;
  for_each_result_sorted(log, [&](const nlohmann::json& line) {
    const std::size_t g = line.value("gait_index", std::size_t{0});
    if (g >= tally.size()) return;
    Tally& t = tally[g];
    ++total;
    ++t.runs;
    const std::string status = line.value("status", "failed");
    if (status == "finished")
      ++t.finished;
    else if (status == "fallen")
      ++t.fallen;
    else
      ++t.failed;
    if (status == "failed" || !line["objective"].is_number()) return;
    if (t.best.is_null() || line["objective"].get<double>() > t.best["objective"].get<double>())
      t.best = line;
  });
  nlohmann::json by_gait = nlohmann::json::array();
  for (std::size_t g = 0; g < gaits.size(); ++g) {
    const Tally& t = tally[g];
    by_gait.push_back({{"gait", gaits[g]},
                       {"runs", t.runs},
                       {"finished", t.finished},
                       {"fallen", t.fallen},
                       {"failed", t.failed},
                       {"best", t.best}});
  }
  return {{"runs", total}, {"by_gait", by_gait}};
}

void write_summary(const std::filesystem::path& log, const std::filesystem::path& out,
                   const std::vector<std::string>& gaits) {
  std::ofstream o(out);
  if (!o) throw std::runtime_error("cannot write '" + out.string() + "'");
  o << search_summary(log, gaits).dump(2) << '\n';
}

}  // namespace gaitsweep::reports
