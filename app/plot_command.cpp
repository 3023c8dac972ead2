// gaitsweep plot: the seed's figures from a run trace.

#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "engine/file_io.hpp"
#include "reports/trace_plots.hpp"

namespace gaitsweep::cli {

void add_plot_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string trace;
    std::string out = "plots";
    std::optional<double> heading;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("plot", "Plot a run trace: CPG states, footfalls, tracking of L0, attitude, yaw");
  cmd->add_option("trace", o->trace, "a CSV written by gaitsweep run --trace")->required();
  cmd->add_option("--out", o->out, "folder for the PNG and SVG files")->capture_default_str();
  cmd->add_option("--heading", o->heading, "the run's psi_target [rad]: adds the yaw-vs-target figure");
  cmd->callback([o, &exit_code] {
    engine::require_output_folder(o->out, "--out");
    const reports::Trace t = reports::read_trace(o->trace);
    for (const auto& stem : reports::plot_trace(t, o->out, o->heading.value_or(0.0), o->heading.has_value()))
      std::printf("wrote %s.png, %s.svg\n", stem.string().c_str(), stem.string().c_str());
    exit_code = kExitOk;
  });
}

}  // namespace gaitsweep::cli
