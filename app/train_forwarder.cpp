// gaitsweep train, as the gaitsweep command sees it: the learners link LibTorch, whose loading alone costs
// about half a second, so they live in their own executable beside this one (gaitsweep-train, built when
// LibTorch is found) and `gaitsweep train ...` hands its arguments over to it.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "engine/config_error.hpp"

namespace gaitsweep::cli {

void run_learners(const std::vector<std::string>& args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path helper = self.parent_path() / "gaitsweep-train";
  if (ec || !std::filesystem::exists(helper))
    throw engine::ConfigError(args.front() + ": this gaitsweep was built without LibTorch (no " +
                              helper.string() + "); install libtorch-dev and rebuild");
  std::vector<std::string> all = {helper.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(helper.c_str(), argv.data());
  throw std::runtime_error(args.front() + ": cannot start " + helper.string() + ": " + std::strerror(errno));
}

namespace {

// `gaitsweep NAME args...` runs `gaitsweep-train NAME args...` in this process's place.
void forward(CLI::App& app, const char* name, const char* help) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->prefix_command();
  cmd->set_help_flag();  // the helper prints the help
  cmd->callback([cmd, name] {
    std::vector<std::string> args = {name};
    for (const std::string& a : cmd->remaining()) args.push_back(a);
    run_learners(args);
  });
}

}  // namespace

void add_train_forwarder(CLI::App& app, int& exit_code) {
  forward(app, "train",
          "Learn an A1 policy with PPO or SAC (the seed's section III), resumable; gaitsweep train --help "
          "for more");
  forward(app, "eval",
          "Play a trained policy: speed, CoT, falls, reward terms; gaitsweep eval --help for more");
  (void)exit_code;  // the helper's exit code is the process's
}

}  // namespace gaitsweep::cli
