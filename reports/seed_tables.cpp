#include "reports/seed_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "engine/presets.hpp"
#include "engine/run_result_fields.hpp"
#include "reports/flatten.hpp"

namespace gaitsweep::reports {
namespace {
using gaits::ControllerKind;
using std::nullopt;
using Opt = std::optional<double>;

SeedTable controllers_table(const std::string& id, const std::string& gait,
                            std::vector<std::vector<Opt>> seed) {
  SeedTable t{id,
              "Seed Table " + id + ": " + gait + ", joint PD vs Cartesian PD vs both (tracking errors of L0)",
              {},
              {}};
  t.columns = {{"Joint PD", gait, ControllerKind::joint},
               {"Cartesian PD", gait, ControllerKind::cartesian},
               {"Both", gait, ControllerKind::both}};
  const char* labels[8][2] = {{"Δx [m]", "dx_L0"},        {"Δy [m]", "dy_L0"},     {"Δz [m]", "dz_L0"},
                              {"Δq0 [rad]", "dq0_L0"},    {"Δq1 [rad]", "dq1_L0"}, {"Δq2 [rad]", "dq2_L0"},
                              {"v_base [m/s]", "v_base"}, {"CoT [-]", "cot"}};
  for (int r = 0; r < 8; ++r) t.rows.push_back({labels[r][0], labels[r][1], seed[r]});
  return t;
}

SeedTable speeds_table(const std::string& id, const std::string& gait, std::vector<std::vector<Opt>> seed) {
  SeedTable t{id, "Seed Table " + id + ": " + gait + ", fastest and slowest (Cartesian PD)", {}, {}};
  t.columns = {{"Fast", gait + "/fast", ControllerKind::cartesian},
               {"Slow", gait + "/slow", ControllerKind::cartesian}};
  const char* labels[6][2] = {{"ω_swing [π rad/s]", "omega_swing_pi"},
                              {"ω_stance [π rad/s]", "omega_stance_pi"},
                              {"T [s]", "duty_cycle"},
                              {"D [-]", "duty_ratio"},
                              {"v_base [m/s]", "v_base"},
                              {"CoT [-]", "cot"}};
  for (int r = 0; r < 6; ++r) t.rows.push_back({labels[r][0], labels[r][1], seed[r]});
  return t;
}

std::string number(const Opt& v) {
  if (!v) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *v);
  return buf;
}

Opt rel_diff(const Opt& ours, const Opt& seed) {
  if (!ours || !seed || *seed == 0) return nullopt;
  return (*ours - *seed) / std::abs(*seed);
}

std::string percent(const Opt& v) {
  if (!v) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.0f %%", 100 * *v);
  return buf;
}

bool has_seed(const SeedTable& t) {
  for (const TableRow& r : t.rows)
    for (const Opt& v : r.seed)
      if (v) return true;
  return false;
}

// Seed Table IX: heading VMC.
SeedTable heading_table() {
  SeedTable ix{
      "IX", "Seed Table IX: trot (Cartesian PD) with and without heading VMC, ψ_target = π/8", {}, {}};
  ix.columns = {{"With VMC", "trot", ControllerKind::cartesian, true, std::numbers::pi / 8},
                {"Without VMC", "trot", ControllerKind::cartesian}};
  ix.rows = {{"T [s]", "duty_cycle", {0.192, 0.186}},
             {"D [-]", "duty_ratio", {1.672, 0.928}},
             {"v_base [m/s]", "v_base", {0.561, 0.6561}},
             {"CoT [-]", "cot", {1.682, 1.7699}},
             {"final yaw [rad]", "final_yaw", {nullopt, nullopt}},
             {"heading settled after [s]", "heading_settle_time", {nullopt, nullopt}}};
  return ix;
}

// The seed's attitude VMC on the box field (section II.E.2.b), with our damper beside it.
SeedTable attitude_table() {
  SeedTable att{"attitude",
                "Attitude VMC (k_att = 80) on the random box field, trot, Cartesian PD, 4 s and 10 s (seed "
                "section II.E.2.b)",
                {},
                {}};
  // 4 s: before the trot's sideways drift reaches the field's side walls (about 5 s); 10 s: the seed's runs,
  // walls included. Over replicates the fall rate says what one run cannot.
  for (double seconds : {4.0, 10.0}) {
    const std::string at = seconds == 4.0 ? ", 4 s" : ", 10 s";
    att.columns.push_back({"With VMC" + at, "trot", ControllerKind::cartesian, false, 0, 80,
                           engine::TerrainKind::boxes, 0, seconds});
    att.columns.push_back({"Without VMC" + at, "trot", ControllerKind::cartesian, false, 0, 0,
                           engine::TerrainKind::boxes, 0, seconds});
    att.columns.push_back({"VMC + damper d_att 100 (ours)" + at, "trot", ControllerKind::cartesian, false, 0,
                           80, engine::TerrainKind::boxes, 100, seconds});
  }
  for (const auto& [label, key] :
       std::vector<std::pair<std::string, std::string>>{{"roll std [rad]", "roll_std"},
                                                        {"pitch std [rad]", "pitch_std"},
                                                        {"max abs roll [rad]", "roll_max_abs"},
                                                        {"max abs pitch [rad]", "pitch_max_abs"},
                                                        {"v_base [m/s]", "v_base"},
                                                        {"CoT [-]", "cot"},
                                                        {"VMC active [fraction]", "vmc_fraction"},
                                                        {"fell (1) or not (0)", "fell"}})
    att.rows.push_back({label, key, std::vector<Opt>(att.columns.size(), nullopt)});
  return att;
}

// Ours: the six gaits' presets side by side.
SeedTable six_gaits_table() {
  SeedTable six{
      "gaits", "All six gaits side by side (the seed's hand-tuned presets, their own controllers)", {}, {}};
  for (const char* g : {"trot", "pace", "bound", "walk", "pronk", "gallop"})
    six.columns.push_back({g, g, nullopt});
  for (const auto& [label, key] :
       std::vector<std::pair<std::string, std::string>>{{"v_base [m/s]", "v_base"},
                                                        {"CoT [-]", "cot"},
                                                        {"T [s]", "duty_cycle"},
                                                        {"D [-]", "duty_ratio"},
                                                        {"Froude number v²/(g h) [-]", "froude"},
                                                        {"fell (1) or not (0)", "fell"},
                                                        {"objective (eq. 16)", "objective"}})
    six.rows.push_back({label, key, std::vector<Opt>(6, nullopt)});
  return six;
}

}  // namespace

std::vector<SeedTable> seed_tables() {
  std::vector<SeedTable> t;
  t.push_back(controllers_table("I", "trot",
                                {{0.01, 0, 0},
                                 {0.006, 0.002, 0.003},
                                 {0.015, 0.01, 0.008},
                                 {0.015, 0.0075, 0.01},
                                 {0.05, 0, 0},
                                 {0.08, 0.06, 0.04},
                                 {0.4087, 0.6561, 0.6283},
                                 {3.7604, 1.7699, 2.0536}}));
  t.push_back(speeds_table("II", "trot",
                           {{32, 8}, {16, 4}, {0.09, 0.366}, {1.24, 1.18}, {1.308, 0.26}, {2.74, 2.15}}));
  t.push_back(controllers_table("III", "pace",
                                {{0.016, 0, 0},
                                 {0.005, 0.004, 0.003},
                                 {0.015, 0.01, 0.01},
                                 {0.03, 0.025, 0.02},
                                 {0.07, 0, 0},
                                 {0.09, 0.09, 0.08},
                                 {0.2484, 0.3471, 0.3306},
                                 {3.2630, 1.6609, 1.9649}}));
  t.push_back(speeds_table(
      "IV", "pace", {{48, 16}, {12, 4}, {0.105, 0.243}, {0.692, 1.102}, {0.8725, 0.3471}, {3.10, 1.66}}));
  t.push_back(controllers_table("V", "bound",
                                {{0.015, 0.007, 0},
                                 {0.002, 0, 0.0007},
                                 {0.01, 0.01, 0.006},
                                 {0.008, 0.0035, 0.0035},
                                 {0.07, 0.015, 0},
                                 {0.02, 0.05, 0.03},
                                 {0.276, 0.300, 0.250},
                                 {4.095, 2.123, 2.946}}));
  t.push_back(speeds_table("VI", "bound",
                           {{48, 16}, {12, 4}, {0.11, 0.23}, {4.46, 0.67}, {0.863, 0.300}, {2.74, 2.15}}));
  t.push_back(controllers_table("VII", "walk",
                                {{0.016, 0, 0},
                                 {0.007, 0.003, 0.003},
                                 {0.015, 0.01, 0.008},
                                 {0.01, 0.009, 0.01},
                                 {0.075, 0, 0},
                                 {0.03, 0.05, 0.04},
                                 {0.1555, 0.4905, 0.2877},
                                 {11.4158, 2.3282, 4.5875}}));
  t.push_back(speeds_table("VIII", "walk",
                           {{54, 16}, {18, 4}, {0.066, 0.215}, {1.74, 0.564}, {0.79, 0.49}, {9.15, 2.31}}));

  t.push_back(heading_table());
  t.push_back(attitude_table());
  t.push_back(six_gaits_table());
  return t;
}

engine::Scenario scenario_of(const TableColumn& c, double duration) {
  engine::Scenario s;
  s.preset = c.preset;
  s.params = engine::preset_params(c.preset);
  if (c.controller) s.params.controller = *c.controller;
  s.params.heading_control = c.heading;
  s.params.psi_target = c.psi_target;
  s.params.k_att = c.k_att;
  s.params.d_att = c.d_att;
  s.terrain = c.terrain;
  s.duration = c.duration > 0 ? c.duration : duration;
  return s;
}

std::optional<double> table_value(const TableRow& row, const engine::RunResult& r,
                                  const engine::Scenario& s) {
  if (row.key == "omega_swing_pi") return s.params.hopf.omega_swing / std::numbers::pi;
  if (row.key == "omega_stance_pi") return s.params.hopf.omega_stance / std::numbers::pi;
  if (row.key == "fell") return r.fallen ? 1.0 : 0.0;
  if (row.key == "froude") return r.v_base * r.v_base / (9.81 * s.params.foot.h);
  return engine::metric_value(r, row.key);
}

CellStats cell_stats(const TableRow& row, const std::vector<engine::RunResult>& replicates,
                     const engine::Scenario& scenario) {
  std::vector<double> v;
  for (const engine::RunResult& r : replicates)
    if (const Opt x = table_value(row, r, scenario)) v.push_back(*x);
  CellStats c;
  c.n = v.size();
  if (v.empty()) return c;
  double sum = 0;
  for (double x : v) sum += x;
  c.mean = sum / static_cast<double>(v.size());
  double sq = 0;
  for (double x : v) sq += (x - c.mean) * (x - c.mean);
  c.std_dev = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  c.min = *std::min_element(v.begin(), v.end());
  c.max = *std::max_element(v.begin(), v.end());
  return c;
}

engine::Scenario replicate_of(const engine::Scenario& column, std::uint64_t k) {
  engine::Scenario s = column;
  s.replicate = k;
  if (s.terrain == engine::TerrainKind::boxes) s.seed = column.seed + k;  // a box field of its own
  return s;
}

namespace {

// The statistic when the cell has a value (GCC 12 warns falsely on `n ? Opt(x) : nullopt`).
Opt defined(const CellStats& c, double v) {
  Opt o;
  if (c.n > 0) o.emplace(v);
  return o;
}

std::string cell_text(const CellStats& c, std::size_t replicates) {
  if (c.n == 0) return "—";
  if (replicates <= 1) return number(c.mean);
  return number(c.mean) + " ± " + number(c.std_dev);
}

}  // namespace

std::string tables_markdown(const std::vector<SeedTable>& tables, const TableResults& results,
                            const std::vector<std::vector<engine::Scenario>>& scenarios) {
  std::ostringstream md;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const SeedTable& t = tables[i];
    const bool seed = has_seed(t);
    md << "### " << t.title << "\n\n|  |";
    for (const TableColumn& c : t.columns)
      md << (seed ? " " + c.label + " (ours) | seed | Δ |" : " " + c.label + " |");
    md << "\n|---|";
    for (std::size_t c = 0; c < t.columns.size(); ++c) md << (seed ? "---:|---:|---:|" : "---:|");
    md << "\n";
    for (const TableRow& row : t.rows) {
      md << "| " << row.label << " |";
      for (std::size_t c = 0; c < t.columns.size(); ++c) {
        const std::size_t k = results[i][c].size();
        const CellStats ours = cell_stats(row, results[i][c], scenarios[i][c]);
        const Opt mean = defined(ours, ours.mean);
        if (seed)
          md << " " << cell_text(ours, k) << " | " << number(row.seed[c]) << " | "
             << percent(rel_diff(mean, row.seed[c]))
             << (row.seed[c] && k > 1 && ours.outside(*row.seed[c]) ? " ✗" : "") << " |";
        else
          md << " " << cell_text(ours, k) << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  return md.str();
}

std::string tables_csv(const std::vector<SeedTable>& tables, const TableResults& results,
                       const std::vector<std::vector<engine::Scenario>>& scenarios) {
  std::ostringstream csv;
  csv << "table,column,row,ours,seed,rel_diff,ours_std,ours_min,ours_max,replicates,seed_outside\n";
  for (std::size_t i = 0; i < tables.size(); ++i)
    for (const TableRow& row : tables[i].rows)
      for (std::size_t c = 0; c < tables[i].columns.size(); ++c) {
        const CellStats ours = cell_stats(row, results[i][c], scenarios[i][c]);
        const Opt mean = defined(ours, ours.mean);
        const Opt d = rel_diff(mean, row.seed[c]);
        auto field = [](const Opt& v) { return v ? nlohmann::json(*v).dump() : std::string(); };
        const bool outside = row.seed[c] && ours.outside(*row.seed[c]);
        csv << tables[i].id << ',' << csv_field(tables[i].columns[c].label) << ',' << csv_field(row.label)
            << ',' << field(mean) << ',' << field(row.seed[c]) << ',' << field(d) << ','
            << field(defined(ours, ours.std_dev)) << ',' << field(defined(ours, ours.min)) << ','
            << field(defined(ours, ours.max)) << ',' << ours.n << ','
            << (row.seed[c] && ours.n ? (outside ? "true" : "false") : "") << '\n';
      }
  return csv.str();
}

nlohmann::json tables_json(const std::vector<SeedTable>& tables, const TableResults& results,
                           const std::vector<std::vector<engine::Scenario>>& scenarios) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < tables.size(); ++i) {
    nlohmann::json t = {{"id", tables[i].id}, {"title", tables[i].title}, {"cells", nlohmann::json::array()}};
    for (const TableRow& row : tables[i].rows)
      for (std::size_t c = 0; c < tables[i].columns.size(); ++c) {
        const CellStats ours = cell_stats(row, results[i][c], scenarios[i][c]);
        const Opt mean = defined(ours, ours.mean);
        auto j = [](const Opt& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
        t["cells"].push_back(
            {{"column", tables[i].columns[c].label},
             {"row", row.label},
             {"key", row.key},
             {"ours", j(mean)},
             {"ours_std", j(defined(ours, ours.std_dev))},
             {"ours_min", j(defined(ours, ours.min))},
             {"ours_max", j(defined(ours, ours.max))},
             {"replicates", ours.n},
             {"seed", j(row.seed[c])},
             {"rel_diff", j(rel_diff(mean, row.seed[c]))},
             {"seed_outside",
              row.seed[c] && ours.n ? nlohmann::json(ours.outside(*row.seed[c])) : nlohmann::json(nullptr)}});
      }
    out.push_back(t);
  }
  return out;
}

}  // namespace gaitsweep::reports
