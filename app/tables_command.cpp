// gaitsweep tables: the scenarios behind the seed's result tables, run in parallel, written in the seed's
// layout next to the seed's published numbers, with the matching figures.

#include <chrono>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "engine/file_io.hpp"
#include "reports/energy_table.hpp"
#include "reports/figure.hpp"
#include "reports/seed_tables_report.hpp"

namespace gaitsweep::cli {

namespace {
// Held-out episodes of each kind a policy's eval.json must hold for Table XI.
constexpr int kRlEpisodes = 10;
}  // namespace

void add_tables_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string out = "tables";
    int threads = 0;
    double duration = 10.0;
    std::size_t replicates = 8;
    std::vector<std::string> rl;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("tables", "Reproduce the seed's tables I-IX (and two more) with the figures");
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores)")->check(threads_range());
  cmd->add_option("--duration", o->duration, "simulated seconds per run [s]")->capture_default_str();
  cmd->add_option("--replicates", o->replicates,
                  "runs per cell, each an independent CPG start (and box field): cells are mean +- sd")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--rl", o->rl,
                  "gaitsweep train folders of the straight task (several seeds per w_e), each evaluated on "
                  ">= 10 episodes: write Table XI (table_xi.md, table_xi.csv) and the learning curves "
                  "(rl_curves.png) instead of the CPG tables");
  cmd->callback([o, &exit_code] {
    engine::require_output_folder(o->out, "--out");
    if (!o->rl.empty()) {
      std::vector<reports::TrainedPolicy> policies;
      for (const std::string& d : o->rl) policies.push_back(reports::read_trained_policy(d, kRlEpisodes));
      reports::check_energy_cells(policies);
      const std::filesystem::path out(o->out);
      std::filesystem::create_directories(out);
      const std::string md = reports::energy_table_markdown(policies);
      engine::write_file(out / "table_xi.md", md);
      engine::write_file(out / "table_xi.csv", reports::energy_table_csv(policies));
      std::string figure = ", rl_curves.png, rl_curves.svg";
      try {
        reports::render(reports::energy_curves_figure(policies), out / "rl_curves");
      } catch (const std::runtime_error& e) {
        figure = " (no figure: " + std::string(e.what()) + ")";
      }
      std::printf("%s\nwrote %s, table_xi.csv%s\n", md.c_str(), (out / "table_xi.md").string().c_str(),
                  figure.c_str());
      exit_code = kExitOk;
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const reports::TablesSummary s = reports::write_seed_tables_report(
        sim::default_a1_model(), o->out, o->duration, o->threads, o->replicates);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "%zu runs (%zu replicates per cell) and %zu traced runs in %.1f s on %d threads\nwrote %s, "
        "tables.csv, "
        "tables.json, plots/\n",
        s.runs, s.replicates, s.traced_runs, wall, s.threads,
        (std::filesystem::path(o->out) / "tables.md").string().c_str());
    exit_code = kExitOk;
  });
}

}  // namespace gaitsweep::cli
