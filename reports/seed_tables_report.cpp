#include "reports/seed_tables_report.hpp"

#include <fstream>
#include <numbers>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scheduler.hpp"
#include "reports/seed_tables.hpp"
#include "reports/trace_csv.hpp"
#include "reports/trace_plots.hpp"

namespace gaitsweep::reports {
namespace {

struct Traced {
  std::string name;
  TableColumn column;
};

// The runs behind the figures, traced.
std::vector<Traced> traced_runs() {
  using engine::TerrainKind;
  using gaits::ControllerKind;
  return {
      {"trot_cartesian", {.label = "", .preset = "trot", .controller = ControllerKind::cartesian}},
      {"trot_joint", {.label = "", .preset = "trot", .controller = ControllerKind::joint}},
      {"trot_both", {.label = "", .preset = "trot", .controller = ControllerKind::both}},
      {"trot_heading",
       {.label = "",
        .preset = "trot",
        .controller = ControllerKind::cartesian,
        .heading = true,
        .psi_target = std::numbers::pi / 8}},
      // 4 s on the box field: after about 5 s the trot's sideways drift reaches the side walls.
      {"trot_boxes_vmc",
       {.label = "",
        .preset = "trot",
        .controller = ControllerKind::cartesian,
        .k_att = 80,
        .terrain = TerrainKind::boxes,
        .duration = 4}},
      {"trot_boxes_open_loop",
       {.label = "",
        .preset = "trot",
        .controller = ControllerKind::cartesian,
        .terrain = TerrainKind::boxes,
        .duration = 4}},
      {"trot_boxes_vmc_damped",
       {.label = "",
        .preset = "trot",
        .controller = ControllerKind::cartesian,
        .k_att = 80,
        .terrain = TerrainKind::boxes,
        .d_att = 100,
        .duration = 4}},
      {"trot_flat_vmc",
       {.label = "", .preset = "trot", .controller = ControllerKind::cartesian, .k_att = 80}},
  };
}

// Every table's columns, each on `replicates` replicates: the scenarios per table and column, and their runs.
struct TableRuns {
  std::vector<std::vector<engine::Scenario>> scenarios;
  TableResults results;
  std::size_t runs = 0;
};

TableRuns run_tables(const sim::A1Model& model, engine::Scheduler& scheduler,
                     const std::vector<SeedTable>& tables, double duration, std::size_t replicates) {
  TableRuns out;
  std::vector<engine::Scenario> flat;
  for (const SeedTable& t : tables) {
    out.scenarios.emplace_back();
    for (const TableColumn& c : t.columns) {
      out.scenarios.back().push_back(scenario_of(c, duration));
      engine::validate(out.scenarios.back().back());
      for (std::size_t k = 0; k < replicates; ++k)
        flat.push_back(replicate_of(out.scenarios.back().back(), k));
    }
  }
  const std::vector<engine::RunResult> results = scheduler.run_batch(model, flat);
  out.runs = flat.size();
  std::size_t k = 0;
  for (const SeedTable& t : tables) {
    out.results.emplace_back();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      out.results.back().emplace_back();
      for (std::size_t r = 0; r < replicates; ++r) out.results.back().back().push_back(results[k++]);
    }
  }
  return out;
}

// The traced runs written to OUT/traces/, and the seed's figures drawn from them into OUT/plots/.
void write_figures(const sim::A1Model& model, engine::Scheduler& scheduler, const std::vector<Traced>& traced,
                   const std::filesystem::path& out, double duration) {
  scheduler.for_each(traced.size(), [&](std::size_t i) {
    engine::OutputFile csv(out / "traces" / (traced[i].name + ".csv"));
    engine::TraceWriter writer(csv.stream(), 2);
    (void)engine::run_scenario(model, scenario_of(traced[i].column, duration), &writer);
    csv.commit();
  });
  auto trace = [&](const std::string& name) { return read_trace(out / "traces" / (name + ".csv")); };
  const Trace cart = trace("trot_cartesian");
  render(cpg_states_figure(cart, {2.0}), out / "plots" / "fig10_cpg_states_trot");
  render(footfall_figure(cart, {1.0}), out / "plots" / "fig11_footfall_trot");
  render(tracking_figure(trace("trot_joint"), 0, {0.6}), out / "plots" / "fig7_tracking_joint_pd");
  render(tracking_figure(cart, 0, {0.6}), out / "plots" / "fig8_tracking_cartesian_pd");
  render(tracking_figure(trace("trot_both"), 0, {0.6}), out / "plots" / "fig9_tracking_both");
  render(yaw_figure(trace("trot_heading"), std::numbers::pi / 8), out / "plots" / "fig26_heading");
  const Trace boxes_vmc = trace("trot_boxes_vmc"), boxes_open = trace("trot_boxes_open_loop");
  render(attitude_figure(boxes_open, "open loop", &boxes_vmc, "attitude VMC"),
         out / "plots" / "fig27_attitude_boxes");
  const Trace boxes_damped = trace("trot_boxes_vmc_damped");
  render(attitude_figure(boxes_open, "open loop", &boxes_damped, "VMC + damper"),
         out / "plots" / "fig27b_attitude_boxes_damped");
  const Trace flat_vmc = trace("trot_flat_vmc");
  render(attitude_figure(cart, "open loop", &flat_vmc, "attitude VMC"),
         out / "plots" / "fig28_attitude_flat");
}

// tables.md: how the cells were measured, the tables, and the figures.
std::string tables_page(const std::vector<SeedTable>& tables, const TableRuns& runs, double duration,
                        std::size_t replicates) {
  std::ostringstream md;
  md << "# The seed's result tables, reproduced by gaitsweep\n\n"
     << "Each cell: the seed's hand-tuned preset, " << duration
     << " s after 1 s of settling (unless stated), flat ground unless stated, measured over " << replicates
     << " replicate(s): independent CPG starts (replicate 0 is seed 0's own start), and on the box field "
        "each "
        "replicate its own field. Ours is the mean ± the standard deviation of single runs; beside it the "
        "seed's "
        "published number and the relative difference (mean - seed) / |seed|; ✗ marks a seed value outside "
        "our "
        "mean ± 2 sd, i.e. one a single run of ours would rarely give. A fell row is the fall rate. Tracking "
        "errors are mean absolute errors of leg L0 (FR); CoT is eq. 27 with m = 12 kg, g = 9.81 as in the "
        "seed.\n\n"
     << tables_markdown(tables, runs.results, runs.scenarios)
     << "## Figures\n\nEvery figure shows one run: replicate 0 (seed 0's CPG start and box field).\n\n"
     << "![Fig. 10: CPG states, trot, Cartesian PD](plots/fig10_cpg_states_trot.png)\n\n"
     << "![Fig. 11: foot contacts, trot](plots/fig11_footfall_trot.png)\n\n"
     << "![Fig. 7: tracking of L0 with joint PD](plots/fig7_tracking_joint_pd.png)\n\n"
     << "![Fig. 8: tracking of L0 with Cartesian PD](plots/fig8_tracking_cartesian_pd.png)\n\n"
     << "![Fig. 9: tracking of L0 with both](plots/fig9_tracking_both.png)\n\n"
     << "![Fig. 26: heading VMC, psi_target = pi/8](plots/fig26_heading.png)\n\n"
     << "![Fig. 27: roll and pitch on the box field, open loop vs attitude "
        "VMC](plots/fig27_attitude_boxes.png)\n\n"
     << "![Fig. 27 (ours): the same with the attitude damper d_att = "
        "100](plots/fig27b_attitude_boxes_damped.png)\n\n"
     << "![Fig. 28: roll and pitch on flat ground, open loop vs attitude "
        "VMC](plots/fig28_attitude_flat.png)\n";
  return md.str();
}

}  // namespace

TablesSummary write_seed_tables_report(const sim::A1Model& model, const std::filesystem::path& out,
                                       double duration, int threads, std::size_t replicates) {
  if (replicates < 1 || replicates > 1000)
    throw engine::ConfigError("--replicates " + std::to_string(replicates) +
                              " is out of range; expected 1 to 1000");
  std::filesystem::create_directories(out / "plots");
  std::filesystem::create_directories(out / "traces");
  engine::Scheduler scheduler(threads);
  const std::vector<SeedTable> tables = seed_tables();
  const TableRuns runs = run_tables(model, scheduler, tables, duration, replicates);
  const std::vector<Traced> traced = traced_runs();
  write_figures(model, scheduler, traced, out, duration);
  engine::write_file(out / "tables.md", tables_page(tables, runs, duration, replicates));
  engine::write_file(out / "tables.csv", tables_csv(tables, runs.results, runs.scenarios));
  engine::write_file(out / "tables.json", tables_json(tables, runs.results, runs.scenarios).dump(2) + '\n');
  return {runs.runs, traced.size(), scheduler.threads(), replicates};
}

}  // namespace gaitsweep::reports
