#include "reports/candidates.hpp"

#include <stdexcept>

#include "engine/file_io.hpp"
#include "reports/flatten.hpp"

namespace gaitsweep::reports {

std::size_t write_candidates_csv(const std::vector<CandidateRow>& rows, const std::filesystem::path& csv,
                                 const std::vector<std::string>& dimensions) {
  engine::OutputFile file(csv);
  std::ostream& out = file.stream();
  out << "gait,candidate,rung";
  for (const std::string& d : dimensions) out << ',' << d;
  out << ",runs,mean,std_dev,std_error,median,cvar,min,max,fall_rate,score,v_base_mean,cot_mean\n";
  for (const CandidateRow& c : rows) {
    out << csv_field(c.gait) << ',' << c.candidate << ',' << (c.rung ? nlohmann::json(*c.rung).dump() : "");
    for (const std::string& d : dimensions) {
      std::string cell;
      for (const auto& [k, v] : c.point)
        if (k == d) cell = csv_field(v);
      out << ',' << cell;
    }
    const engine::ReplicateStats& s = c.stats;
    out << ',' << s.runs;
    for (double v : {s.mean, s.std_dev, s.std_error, s.median, s.cvar, s.min, s.max, s.fall_rate, s.score,
                     c.v_base_mean})
      out << ',' << nlohmann::json(v).dump();
    out << ',' << (c.cot_mean ? nlohmann::json(*c.cot_mean).dump() : "") << '\n';
  }
  file.commit();
  return rows.size();
}

}  // namespace gaitsweep::reports
