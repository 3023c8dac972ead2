#include "reports/results_csv.hpp"

#include <fstream>
#include <map>
#include <stdexcept>

#include "engine/file_io.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "engine/run_result_json.hpp"
#include "reports/flatten.hpp"

namespace gaitsweep::reports {

std::vector<std::string> metric_columns() {
  std::vector<std::string> names;
  nlohmann::json j = engine::to_json(engine::RunResult{});
  j.erase("status");
  for (const auto& [name, value] : flatten(j)) names.push_back(name);
  return names;
}

std::size_t write_results_csv(const std::filesystem::path& log, const std::filesystem::path& csv,
                              const std::vector<std::string>& dimensions,
                              const engine::RecordFilter& filter) {
  engine::OutputFile file(csv);
  std::ostream& out = file.stream();
  const std::vector<std::string> metrics = metric_columns();
  out << "run_id,index,gait,seed";
  for (const std::string& d : dimensions) out << ',' << d;
  out << ",status,failure";
  for (const std::string& m : metrics) out << ',' << m;
  out << '\n';
  const std::size_t rows = engine::for_each_record_sorted(
      log,
      [&](const engine::RunRecord& record) {
        const nlohmann::json line = engine::to_json(record);
        std::map<std::string, nlohmann::json> cells;
        for (auto& [k, v] : flatten(line)) cells.emplace(k, v);
        auto cell = [&](const std::string& k) {
          const auto it = cells.find(k);
          return it == cells.end() ? std::string() : csv_field(it->second);
        };
        out << cell("run_id") << ',' << cell("index") << ',' << cell("gait") << ',' << cell("seed");
        for (const std::string& d : dimensions) out << ',' << cell("point." + d);
        out << ',' << cell("status") << ',' << cell("failure");
        for (const std::string& m : metrics) out << ',' << cell(m);
        out << '\n';
      },
      nullptr, filter);
  file.commit();
  return rows;
}

}  // namespace gaitsweep::reports
