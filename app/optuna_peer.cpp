#include "app/optuna_peer.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "engine/file_io.hpp"
#include "engine/json_input.hpp"

namespace gaitsweep::cli {
namespace {

// Where the package lives: $GAITSWEEP_PYTHONPATH, else the build tree's (set by python/CMakeLists.txt).
std::string package_path() {
  if (const char* p = std::getenv("GAITSWEEP_PYTHONPATH")) return p;
#ifdef GAITSWEEP_PYTHON_DIR
  return GAITSWEEP_PYTHON_DIR;
#else
  return "";
#endif
}

std::string interpreter() {
#ifdef GAITSWEEP_PYTHON_EXECUTABLE
  return GAITSWEEP_PYTHON_EXECUTABLE;
#else
  return "/usr/bin/python3";
#endif
}

// Runs python3 ARGS with the package on PYTHONPATH; its exit code (-1 when it could not start).
int run_python(const std::string& path, std::vector<std::string> args, bool quiet) {
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    ::setenv("PYTHONPATH", path.c_str(), 1);
    if (quiet) {
      std::FILE* null = std::fopen("/dev/null", "w");
      if (null) ::dup2(::fileno(null), STDERR_FILENO);
    }
    args.insert(args.begin(), interpreter());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(child, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::variant<search::PeerResult, std::string> run_optuna_peer(const nlohmann::json& space,
                                                              const nlohmann::json& truth, int seeds,
                                                              int trials, int threads,
                                                              const std::filesystem::path& scratch) {
  const std::string path = package_path();
  if (path.empty()) return std::string("this gaitsweep was built without its Python module (python/)");
  if (run_python(path, {"-c", "import gaitsweep, optuna"}, true) != 0)
    return "python3 cannot import gaitsweep and optuna from " + path +
           " (apt-get install python3-optuna; build the module)";
  std::filesystem::create_directories(scratch);
  const std::filesystem::path input = scratch / "optuna-input.json";
  const std::filesystem::path output = scratch / "optuna.json";
  engine::write_file(
      input,
      nlohmann::json{
          {"space", space}, {"truth", truth}, {"seeds", seeds}, {"trials", trials}, {"threads", threads}}
              .dump() +
          "\n");
  std::filesystem::remove(output);
  const int code = run_python(
      path, {"-m", "gaitsweep.optuna_bench", "--input", input.string(), "--output", output.string()}, false);
  if (code != 0) return "python3 -m gaitsweep.optuna_bench exited with " + std::to_string(code);
  return search::peer_result_from_json(
      engine::parse_json_input(engine::read_file(output, "the Optuna results"), output.string()),
      output.string());
}

}  // namespace gaitsweep::cli
