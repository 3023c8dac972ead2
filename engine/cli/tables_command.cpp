// gaitsweep tables: the scenarios behind the seed's result tables, run in parallel, written in the seed's
// layout next to the seed's published numbers, with the matching figures.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include "engine/cli/commands.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scheduler.hpp"
#include "reports/seed_tables.hpp"
#include "reports/trace_plots.hpp"

namespace gaitsweep::cli {
namespace {

struct Traced {
  std::string name;
  reports::TableColumn column;
};

}  // namespace

void add_tables_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string out = "tables";
    int threads = 0;
    double duration = 10.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("tables", "Reproduce the seed's tables I-IX (and two more) with the figures");
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores)");
  cmd->add_option("--duration", o->duration, "simulated seconds per run [s]")->capture_default_str();
  cmd->callback([o, &exit_code] {
    namespace fs = std::filesystem;
    using gaits::ControllerKind;
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path out = o->out;
    fs::create_directories(out / "plots");
    fs::create_directories(out / "traces");
    const sim::A1Model model = sim::default_a1_model();
    const engine::Scheduler scheduler(o->threads);

    const std::vector<reports::SeedTable> tables = reports::seed_tables();
    std::vector<std::vector<engine::Scenario>> scenarios;
    std::vector<engine::Scenario> flat;
    for (const reports::SeedTable& t : tables) {
      scenarios.emplace_back();
      for (const reports::TableColumn& c : t.columns) {
        scenarios.back().push_back(reports::scenario_of(c, o->duration));
        engine::validate(scenarios.back().back());
        flat.push_back(scenarios.back().back());
      }
    }
    const std::vector<engine::RunResult> results = scheduler.run_batch(model, flat);
    reports::TableResults table_results;
    std::size_t k = 0;
    for (const reports::SeedTable& t : tables) {
      table_results.emplace_back();
      for (std::size_t c = 0; c < t.columns.size(); ++c)
        table_results.back().push_back(engine::to_json(results[k++]));
    }

    // The runs behind the figures, traced.
    const std::vector<Traced> traced = {
        {"trot_cartesian", {"", "trot", ControllerKind::cartesian}},
        {"trot_joint", {"", "trot", ControllerKind::joint}},
        {"trot_both", {"", "trot", ControllerKind::both}},
        {"trot_heading", {"", "trot", ControllerKind::cartesian, true, std::numbers::pi / 8}},
        // 4 s on the box field: after about 5 s the trot's sideways drift reaches the side walls.
        {"trot_boxes_vmc",
         {"", "trot", ControllerKind::cartesian, false, 0, 80, engine::TerrainKind::boxes, 0, 4}},
        {"trot_boxes_open_loop",
         {"", "trot", ControllerKind::cartesian, false, 0, 0, engine::TerrainKind::boxes, 0, 4}},
        {"trot_boxes_vmc_damped",
         {"", "trot", ControllerKind::cartesian, false, 0, 80, engine::TerrainKind::boxes, 100, 4}},
        {"trot_flat_vmc", {"", "trot", ControllerKind::cartesian, false, 0, 80}},
    };
    scheduler.for_each(traced.size(), [&](std::size_t i) {
      std::ofstream csv(out / "traces" / (traced[i].name + ".csv"));
      engine::TraceWriter writer(csv, 2);
      (void)engine::run_scenario(model, reports::scenario_of(traced[i].column, o->duration), &writer);
    });
    auto trace = [&](const std::string& name) {
      return reports::read_trace(out / "traces" / (name + ".csv"));
    };
    const reports::Trace cart = trace("trot_cartesian");
    reports::render(reports::cpg_states_figure(cart, {2.0}), out / "plots" / "fig10_cpg_states_trot");
    reports::render(reports::footfall_figure(cart, {1.0}), out / "plots" / "fig11_footfall_trot");
    reports::render(reports::tracking_figure(trace("trot_joint"), 0, {0.6}),
                    out / "plots" / "fig7_tracking_joint_pd");
    reports::render(reports::tracking_figure(cart, 0, {0.6}), out / "plots" / "fig8_tracking_cartesian_pd");
    reports::render(reports::tracking_figure(trace("trot_both"), 0, {0.6}),
                    out / "plots" / "fig9_tracking_both");
    reports::render(reports::yaw_figure(trace("trot_heading"), std::numbers::pi / 8),
                    out / "plots" / "fig26_heading");
    const reports::Trace boxes_vmc = trace("trot_boxes_vmc"), boxes_open = trace("trot_boxes_open_loop");
    reports::render(reports::attitude_figure(boxes_open, "open loop", &boxes_vmc, "attitude VMC"),
                    out / "plots" / "fig27_attitude_boxes");
    const reports::Trace boxes_damped = trace("trot_boxes_vmc_damped");
    reports::render(reports::attitude_figure(boxes_open, "open loop", &boxes_damped, "VMC + damper"),
                    out / "plots" / "fig27b_attitude_boxes_damped");
    const reports::Trace flat_vmc = trace("trot_flat_vmc");
    reports::render(reports::attitude_figure(cart, "open loop", &flat_vmc, "attitude VMC"),
                    out / "plots" / "fig28_attitude_flat");

    std::ostringstream md;
    md << "# The seed's result tables, reproduced by gaitsweep\n\n"
       << "Each run: the seed's hand-tuned preset, " << o->duration
       << " s after 1 s of settling, flat ground unless stated, seed 0. Our value, the seed's published "
          "value and "
          "the relative difference (ours - seed) / |seed| stand side by side. Tracking errors are mean "
          "absolute "
          "errors of leg L0 (FR); CoT is eq. 27 with m = 12 kg, g = 9.81 as in the seed.\n\n"
       << reports::tables_markdown(tables, table_results, scenarios) << "## Figures\n\n"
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
    std::ofstream(out / "tables.md") << md.str();
    std::ofstream(out / "tables.csv") << reports::tables_csv(tables, table_results, scenarios);
    std::ofstream(out / "tables.json")
        << reports::tables_json(tables, table_results, scenarios).dump(2) << '\n';
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "%zu runs and %zu traced runs in %.1f s on %d threads\nwrote %s, tables.csv, tables.json, plots/\n",
        flat.size(), traced.size(), wall, scheduler.threads(), (out / "tables.md").string().c_str());
    exit_code = kExitOk;
  });
}

}  // namespace gaitsweep::cli
