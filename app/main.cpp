// gaitsweep: find, score and benchmark gaits for the Unitree A1 in headless Bullet simulation.

#include "app/commands.hpp"

int main(int argc, char** argv) {
  using namespace gaitsweep::cli;
  CLI::App app{"gaitsweep: find, score and benchmark A1 gaits in headless Bullet simulation"};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  add_run_command(app, exit_code);
  add_search_command(app, exit_code);
  add_merge_command(app, exit_code);
  add_bench_command(app, exit_code);
  add_plot_command(app, exit_code);
  add_report_command(app, exit_code);
  add_tables_command(app, exit_code);
  add_replay_command(app, exit_code);
  add_envelope_command(app, exit_code);
  add_atlas_command(app, exit_code);
  add_train_forwarder(app, exit_code);
  return run_app(app, argc, argv, exit_code);
}
