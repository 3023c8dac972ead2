// gaitsweep.run, gaitsweep.evaluate and the names of the presets: thin calls into engine/run.hpp and the
// scheduler (engine/scheduler.hpp), the runs built from keywords read as a scenario file's keys.

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11_json/pybind11_json.hpp>

#include "bindings.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/json_input.hpp"
#include "engine/presets.hpp"
#include "engine/records/replicate_stats.hpp"
#include "engine/records/run_record.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/scenario_json.hpp"
#include "engine/scheduler.hpp"
#include "engine/trace.hpp"
#include "interrupt.hpp"
#include "reports/trace_csv.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::python {

namespace py = pybind11;
using nlohmann::json;

void require_threads(int threads) {
  if (threads < 0 || threads > 4096)
    throw engine::ConfigError("threads = " + std::to_string(threads) +
                              " is out of range; expected 0 (every core) <= threads <= 4096");
}

namespace {

// A Python value as JSON, nested at most engine::kMaxJsonDepth deep (a 100 000-deep list once overflowed the
// stack of a recursive conversion): None, bool, int, float (finite), str, dict with str keys, list, tuple,
// and anything with __index__ or __float__ (NumPy's scalars).
json json_of(const py::handle& v, const std::string& where, int depth) {
  auto refuse = [&](const std::string& why) -> json {
    throw engine::ConfigError(where + ": " + std::string(py::str(py::repr(v))).substr(0, 200) + " " + why);
  };
  if (depth > engine::kMaxJsonDepth)
    throw engine::ConfigError(where.substr(0, where.find('[')) + ": nested deeper than " +
                              std::to_string(engine::kMaxJsonDepth) + " levels; accepted: at most " +
                              std::to_string(engine::kMaxJsonDepth));
  if (v.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  auto number = [&](double x) -> json {
    if (!std::isfinite(x)) return refuse("is not a finite number");
    return x;
  };
  if (py::isinstance<py::int_>(v) || (!py::isinstance<py::float_>(v) && py::hasattr(v, "__index__"))) {
    const py::int_ i(py::reinterpret_borrow<py::object>(v));
    try {
      return i.cast<std::int64_t>();
    } catch (const py::cast_error&) {
    }
    try {
      return i.cast<std::uint64_t>();
    } catch (const py::cast_error&) {
      return refuse("is a whole number beyond 64 bits");
    }
  }
  if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__"))
    return number(py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>());
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::dict>(v)) {
    json o = json::object();
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(key)) return refuse("has a key that is not a string");
      const std::string k = key.cast<std::string>();
      o[k] = json_of(value, where + "." + k, depth + 1);
    }
    return o;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    json a = json::array();
    std::size_t k = 0;
    for (const py::handle item : v)
      a.push_back(json_of(item, where + "[" + std::to_string(k++) + "]", depth + 1));
    return a;
  }
  return refuse("has no JSON form (numbers, strings, booleans, None, lists and dicts are accepted)");
}

}  // namespace

json to_json(const py::handle& value, std::string_view where) {
  return json_of(value, std::string(where), 1);
}

engine::Scenario scenario_from(const std::string& gait, const py::object& params, const py::kwargs& keywords,
                               std::string_view where) {
  json o = json::object();
  o["preset"] = gait;
  for (const auto& [key, value] : keywords) {
    if (value.is_none()) continue;
    const std::string k = py::str(key);
    o[k] = to_json(value, std::string(where) + " " + k);
  }
  if (!params.is_none()) o["params"] = to_json(params, std::string(where) + " params");
  engine::Scenario s;
  engine::apply_scenario_json(s, o, where);
  engine::validate(s);
  return s;
}

namespace {

py::dict trace_arrays(const std::string& csv) {
  std::istringstream in(csv);
  const reports::Trace t = reports::read_trace(in, "the run's trace");
  py::dict out;
  for (const std::string& name : t.names) {
    const std::vector<double>& c = t.column(name);
    out[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(c.size()), c.data());
  }
  return out;
}

// gaitsweep.run: one run, its metrics as a dict (the keys of `gaitsweep run --json`'s "result").
py::dict run(const std::string& gait, const py::object& params, bool trace, int trace_every,
             const py::kwargs& keywords) {
  if (trace_every < 1)
    throw engine::ConfigError("trace_every = " + std::to_string(trace_every) +
                              " is out of range; expected a whole number >= 1");
  const engine::Scenario s = scenario_from(gait, params, keywords, "gaitsweep.run");
  const sim::A1Model model = sim::default_a1_model();
  std::ostringstream csv;
  engine::RunResult r;
  {
    py::gil_scoped_release unlocked;
    engine::TraceWriter writer(csv, trace_every);
    r = engine::run_scenario(model, s, trace ? &writer : nullptr);
  }
  py::dict out = engine::to_json(r);
  if (trace) out["trace"] = trace_arrays(csv.str());
  return out;
}

// gaitsweep.evaluate: every point over `replicates` CPG starts on the scheduler's threads; per point the
// statistics a search ranks it by (engine/records/replicate_stats.hpp).
py::list evaluate(const py::list& points, std::uint64_t replicates, int threads, const std::string& score,
                  const std::string& gait, const py::object& params, bool results,
                  const py::kwargs& keywords) {
  if (replicates < 1 || replicates > 1000000)
    throw engine::ConfigError("replicates = " + std::to_string(replicates) +
                              " is out of range; expected 1 <= replicates <= 1000000");
  require_threads(threads);
  const engine::ScoreKind kind = engine::parse_enum<engine::ScoreKind>("score", score);
  const engine::Scenario base = scenario_from(gait, params, keywords, "gaitsweep.evaluate");
  std::vector<engine::Scenario> scenarios;
  scenarios.reserve(points.size() * replicates);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "gaitsweep.evaluate points[" + std::to_string(i) + "]";
    engine::Scenario s = base;
    engine::apply_scenario_json(s, to_json(points[i], where), where);
    engine::validate(s);
    const std::uint64_t first = s.replicate;
    for (std::uint64_t r = 0; r < replicates; ++r) {
      s.replicate = first + r;
      scenarios.push_back(s);
    }
  }
  const sim::A1Model model = sim::default_a1_model();
  std::vector<engine::RunResult> runs;
  run_interruptible([&](const std::atomic<bool>& stop) {
    engine::Scheduler scheduler(threads);
    runs = scheduler.run_batch(model, scenarios, &stop);
  });
  py::list out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<double> objectives;
    std::vector<bool> fell;
    py::list metrics;
    for (std::uint64_t r = 0; r < replicates; ++r) {
      engine::RunRecord rec;
      rec.result = runs[i * replicates + r];
      objectives.push_back(engine::replicate_objective(rec));
      fell.push_back(engine::replicate_fell(rec));
      if (results) metrics.append(py::dict(engine::to_json(rec.result)));
    }
    const engine::ReplicateStats st = engine::replicate_stats(objectives, fell, kind);
    py::dict d;
    d["point"] = points[i];
    d["score"] = st.score;
    d["mean"] = st.mean;
    d["std_error"] = st.std_error;
    d["std_dev"] = st.std_dev;
    d["median"] = st.median;
    d["min"] = st.min;
    d["max"] = st.max;
    d["fall_rate"] = st.fall_rate;
    d["runs"] = st.runs;
    d["objectives"] = objectives;
    if (results) d["results"] = metrics;
    out.append(d);
  }
  return out;
}

}  // namespace

void add_run_bindings(py::module_& m) {
  m.def("run", &run, py::arg("gait") = "trot", py::kw_only(), py::arg("params") = py::none(),
        py::arg("trace") = false, py::arg("trace_every") = 1,
        R"(One run of a gait preset, measured as `gaitsweep run` measures it.

gait: a preset (trot, walk, bound, pace, pronk, gallop, or GAIT/VARIANT).
params: a dict of gait parameters applied on top of the preset (g_c, h, d_step, omega_swing, ...).
Any other keyword is a scenario key (duration, seed, replicate, backend, terrain, payload, friction, dt,
stop_on_fall, ...) or a gait parameter (controller="both", g_c=0.05, ...), as in a scenario file.
trace: also return the per-step trace as NumPy arrays under "trace" (every trace_every-th step).

Returns a dict of every metric (v_base, cot, duty_cycle, duty_ratio, objective, fallen, ...);
an undefined metric is None. Raises ValueError for bad input, with the CLI's message.)");
  m.def("evaluate", &evaluate, py::arg("points"), py::kw_only(), py::arg("replicates") = 1,
        py::arg("threads") = 0, py::arg("score") = "mean", py::arg("gait") = "trot",
        py::arg("params") = py::none(), py::arg("results") = false,
        R"(Scores many points in parallel on gaitsweep's scheduler, with the GIL released.

points: a list of dicts, each applied (as scenario or gait-parameter keys) on top of the base that the
other keywords give (the keywords of run). Each point runs `replicates` times from independent CPG starts
(replicate k, k + 1, ... from the keyword replicate=k, 0 by default), on `threads` threads (0: every core); the result does not depend on `threads`.
score: mean | median | cvar | min of the replicates' objectives (a fall or failure scores 0).

Returns one dict per point: point, score, mean, std_error, std_dev, median, min, max, fall_rate, runs,
objectives (per replicate) and, with results=True, every run's metrics. Ctrl-C stops dispatching and
raises KeyboardInterrupt.)");
  m.def("presets", &engine::preset_names, "The gait presets run accepts.");
  m.def(
      "scenario_keys", [] { return engine::accepted_scenario_keys(); },
      "The scenario keys run and evaluate accept besides gait parameters.");
}

}  // namespace gaitsweep::python
