// gaitsweep.search: the sweep of `gaitsweep search` (search/sweep.hpp) into the same folder, with the same
// outputs (reports/search_outputs.hpp), resumable, interrupted by Ctrl-C between runs.

#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <pybind11_json/pybind11_json.hpp>

#include "bindings.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "interrupt.hpp"
#include "reports/front_report.hpp"
#include "reports/search_outputs.hpp"
#include "search/front.hpp"
#include "search/record_filter.hpp"
#include "search/search_spec.hpp"
#include "search/sweep.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::python {

namespace py = pybind11;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A dict is the specification; a str or path names a file, or else a shipped preset.
json spec_json(const py::object& spec, std::string& where) {
  if (py::isinstance<py::dict>(spec)) {
    where = "gaitsweep.search spec";
    return to_json(spec, where);
  }
  if (!py::isinstance<py::str>(spec) && !py::hasattr(spec, "__fspath__"))
    throw engine::ConfigError("gaitsweep.search: spec must be a dict, a file path or a preset name; got " +
                              std::string(py::str(py::repr(spec))));
  const std::string text = py::str(py::module_::import("os").attr("fspath")(spec));
  if (fs::exists(text)) {
    where = text;
    return engine::parse_json_input(engine::read_file(text, "spec"), text);
  }
  std::string presets;
  for (const std::string& n : search::search_preset_names()) {
    if (n == text) {
      where = "preset " + text;
      return search::search_preset(text);
    }
    presets += (presets.empty() ? "" : ", ") + n;
  }
  throw engine::ConfigError("spec = '" + text +
                            "' is neither a file nor a shipped preset; presets: " + presets);
}

py::dict search(const py::object& spec, const fs::path& out, int threads, std::size_t batch) {
  require_threads(threads);
  engine::require_output_folder(out, "out");
  std::string where;
  const search::SearchSpec parsed = search::parse_search_spec(spec_json(spec, where), where);
  const sim::A1Model model = sim::default_a1_model();
  search::SweepOutcome outcome;
  run_interruptible([&](const std::atomic<bool>& stop) {
    search::SweepOptions o;
    o.out_dir = out;
    o.threads = threads;
    o.batch_size = batch;
    o.stop = &stop;
    outcome = search::run_sweep(model, parsed, o);
  });
  py::dict summary;
  if (parsed.multi_objective()) {  // the CLI's outputs of a multi-objective search; front.json is the answer
    const engine::Front front = search::read_front(parsed, out);
    reports::write_front_outputs(out, front, search::outputs_spec(parsed));
    summary = engine::to_json(front);
  } else {
    summary = reports::to_json(reports::write_search_outputs(out, search::outputs_spec(parsed)));
  }
  py::list rejected;
  for (const std::string& r : outcome.rejected) rejected.append(r);
  summary["ignored_lines"] = rejected;
  summary["torn_lines"] = outcome.torn_lines;
  summary["folder"] = out.string();
  return summary;
}

}  // namespace

void add_search_bindings(py::module_& m) {
  m.def("search", &search, py::arg("spec"), py::arg("out"), py::kw_only(), py::arg("threads") = 0,
        py::arg("batch") = 0,
        R"(Runs (or resumes) a search into the folder `out`, as `gaitsweep search --out OUT` does.

spec: a specification dict (the keys of a spec file), a path to one, or a shipped preset name
("smoke", "seed-grid", ...). threads: 0 for every core; the results do not depend on it.
Returns summary.json as a dict (the best run, and the best candidate with its standard error when points
are replicated, per gait), plus "folder" and any log lines that were not counted. A multi-objective spec
("objectives") returns front.json instead: per gait its validated Pareto front, each point's status. The folder holds the same
results.jsonl, results.csv, candidates.csv and summary.json as the CLI's; `gaitsweep report` reads it.
Ctrl-C stops between runs (every finished run is kept; call again to resume) and raises KeyboardInterrupt.)");
  m.def("search_presets", &search::search_preset_names, "The shipped search specifications.");
}

}  // namespace gaitsweep::python
