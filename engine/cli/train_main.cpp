// gaitsweep-train: the learners' executable (it links LibTorch); `gaitsweep train ...` runs it.

#include <exception>
#include <iostream>
#include <stdexcept>

#include "engine/cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace gaitsweep::cli;
  CLI::App app{"gaitsweep train: learn an A1 policy (the seed's section III)"};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  add_train_command(app, exit_code);
  add_rl_bench_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // ConfigError, ModelError: bad input
    std::cerr << "gaitsweep: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gaitsweep: failed: " << e.what() << '\n';
    return kExitFailure;
  }
  return exit_code;
}
