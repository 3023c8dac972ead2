#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>

#include "app/commands.hpp"

namespace gaitsweep::cli {

namespace {

int parse_and_run(CLI::App& app, int argc, char** argv, const int& exit_code) {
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

// What a command printed must reach its reader: standard output on a full disk (or a device that refuses it)
// is a failure, exit 1, not a success that printed nothing.
int checked_stdout(int code) {
  std::cout.flush();
  errno = 0;
  bool flushed = std::fflush(stdout) == 0;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return code;
  if (flushed) {
    // An earlier write failed and its cause is gone: the output is broken already, so one more byte asks
    // the device again (a full disk answers ENOSPC).
    std::clearerr(stdout);
    errno = 0;
    flushed = std::fputc('\n', stdout) != EOF && std::fflush(stdout) == 0;
  }
  std::cerr << "gaitsweep: failed: cannot write to standard output"
            << (!flushed && errno != 0 ? std::string(": ") + std::strerror(errno)
                                       : std::string(" (a write failed)"))
            << '\n';
  return code == kExitOk ? kExitFailure : code;
}

}  // namespace

int run_app(CLI::App& app, int argc, char** argv, const int& exit_code) {
  return checked_stdout(parse_and_run(app, argc, argv, exit_code));
}

}  // namespace gaitsweep::cli
