#include <exception>
#include <iostream>
#include <stdexcept>

#include "app/commands.hpp"

namespace gaitsweep::cli {

int run_app(CLI::App& app, int argc, char** argv, const int& exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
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

}  // namespace gaitsweep::cli
