// gaitsweep merge: join the folders of a sharded search into one.

#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "search/merge.hpp"
#include "search/search_folder.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::cli {

void add_merge_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> dirs;
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("merge", "Join shard folders of one search, checking nothing is missing or twice");
  cmd->add_option("dirs", o->dirs, "the shard folders")->required();
  cmd->add_option("--out", o->out, "the merged folder")->required();
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->callback([o, &exit_code] {
    std::vector<std::filesystem::path> dirs(o->dirs.begin(), o->dirs.end());
    for (const std::filesystem::path& d : dirs)
      engine::require_input_file(d / "search.json", "shard folder " + d.string());
    engine::require_output_folder(o->out, "--out");
    (void)search::merge_searches(dirs, o->out);
    exit_code = write_search_outputs(o->out, search::read_search_record(o->out).spec, o->quiet);
  });
}

}  // namespace gaitsweep::cli
