// gaitsweep-train: the learners' executable (it links LibTorch); `gaitsweep train|eval|bench --suite rl` run
// it.

#include "app/commands.hpp"

int main(int argc, char** argv) {
  using namespace gaitsweep::cli;
  CLI::App app{"gaitsweep train: learn an A1 policy (the seed's section III)"};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  add_train_command(app, exit_code);
  add_eval_command(app, exit_code);
  add_rl_bench_command(app, exit_code);
  return run_app(app, argc, argv, exit_code);
}
