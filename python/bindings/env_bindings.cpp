// gaitsweep.Env and gaitsweep.VecEnv: the learning environment of `gaitsweep train` (rl/a1_env.hpp,
// rl/a1_vector_env.hpp) on NumPy arrays, with the Gymnasium step convention
// (obs, reward, terminated, truncated, info).

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11_json/pybind11_json.hpp>

#include "bindings.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/run_result_json.hpp"
#include "gaits/random.hpp"
#include "rl/a1_env.hpp"
#include "rl/a1_vector_env.hpp"
#include "rl/env_config.hpp"
#include "rl/observation.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::python {

namespace py = pybind11;
using rl::RowMatrix;

namespace {

rl::EnvConfig config_from(const std::string& task, const std::optional<std::string>& observation,
                          const std::optional<std::string>& action, const py::kwargs& fields) {
  std::map<std::string, rl::Setting> values;
  for (const auto& [key, value] : fields) {
    const std::string k = py::str(key);
    if (py::isinstance<py::str>(value)) {  // a field of named values: reward_energy="integral"
      values[k] = value.cast<std::string>();
      continue;
    }
    try {
      values[k] = value.cast<double>();
    } catch (const py::cast_error&) {
      throw engine::ConfigError(k + " = " + std::string(py::str(py::repr(value))) +
                                " is neither a number nor a name; accepted fields: " + [] {
                                  std::string names;
                                  for (const std::string& n : rl::env_field_names())
                                    names += (names.empty() ? "" : ", ") + n;
                                  return names;
                                }());
    }
  }
  return rl::make_env_config(task, observation.value_or(""), action.value_or(""), values);
}

py::dict terms_info(const rl::EnvStep& s) {
  py::dict info;
  for (const auto& [name, value] : s.terms) info[py::str(std::string(name))] = value;
  info["failure"] = s.failure ? py::object(py::str(*s.failure)) : py::object(py::none());
  return info;
}

// One call into an environment at a time. Its calls release the GIL while they simulate, so two Python
// threads could otherwise step the same environment at once (a crash); the second one raises instead.
class OneCallAtATime {
 public:
  OneCallAtATime(std::mutex& m, const char* what) : lock_(m, std::try_to_lock) {
    if (!lock_.owns_lock())
      throw std::runtime_error(std::string(what) +
                               " is in use by another thread; an environment is not shared between threads "
                               "(give each thread its own)");
  }

 private:
  std::unique_lock<std::mutex> lock_;
};

// One environment and the model it simulates. Without a seed, reset() starts episode e of environment 0 of
// a VecEnv with the same seed: derive_seed(derive_seed(seed, 0), e).
class Env {
 public:
  Env(const std::string& task, const std::optional<std::string>& observation,
      const std::optional<std::string>& action, std::uint64_t seed, const py::kwargs& fields)
      : model_(std::make_unique<sim::A1Model>(sim::default_a1_model())),
        env_(std::make_unique<rl::A1Env>(*model_, config_from(task, observation, action, fields))),
        seed_(seed),
        obs_(env_->observation_size()) {}

  Eigen::VectorXd reset(const std::optional<std::uint64_t>& seed) {
    const OneCallAtATime one(busy_, "gaitsweep.Env");
    const std::uint64_t episode =
        seed ? *seed : gaits::derive_seed(gaits::derive_seed(seed_, 0), episodes_++);
    py::gil_scoped_release unlocked;
    env_->reset(episode, obs_);
    return obs_;
  }

  py::tuple step(const Eigen::VectorXd& action) {
    const OneCallAtATime one(busy_, "gaitsweep.Env");
    rl::EnvStep s;
    {
      py::gil_scoped_release unlocked;
      s = env_->step(action, obs_);
    }
    py::dict info = terms_info(s);
    if (s.terminated || s.truncated) info["metrics"] = py::dict(engine::to_json(env_->metrics()));
    return py::make_tuple(obs_, s.reward, s.terminated, s.truncated, info);
  }

  [[nodiscard]] int observation_size() const { return env_->observation_size(); }
  [[nodiscard]] py::dict metrics() const {
    const OneCallAtATime one(busy_, "gaitsweep.Env");
    return engine::to_json(env_->metrics());
  }
  [[nodiscard]] std::vector<std::string> observation_names() const {
    return rl::observation_names(env_->config().observation);
  }

 private:
  std::unique_ptr<sim::A1Model> model_;
  std::unique_ptr<rl::A1Env> env_;
  std::uint64_t seed_;
  std::uint64_t episodes_ = 0;
  Eigen::VectorXd obs_;
  mutable std::mutex busy_;
};

class VecEnv {
 public:
  VecEnv(int n, const std::string& task, const std::optional<std::string>& observation,
         const std::optional<std::string>& action, std::uint64_t seed, int threads,
         const py::kwargs& fields) {
    if (n < 1 || n > 4096)
      throw engine::ConfigError("n = " + std::to_string(n) + " is out of range; expected 1 <= n <= 4096");
    require_threads(threads);
    const rl::EnvConfig config = config_from(task, observation, action, fields);
    model_ = std::make_unique<sim::A1Model>(sim::default_a1_model());
    envs_ = std::make_unique<rl::A1VectorEnv>(*model_, config, n, seed, threads);
  }

  RowMatrix reset() {
    const OneCallAtATime one(busy_, "gaitsweep.VecEnv");
    py::gil_scoped_release unlocked;
    envs_->reset_all(obs_);
    return obs_;
  }

  py::tuple step(const RowMatrix& actions) {
    const OneCallAtATime one(busy_, "gaitsweep.VecEnv");
    rl::VecStep s;
    {
      py::gil_scoped_release unlocked;
      envs_->step(actions, obs_, s);
    }
    py::list episodes;
    for (const rl::EpisodeEnd& e : s.ended) {
      py::dict d;
      d["env"] = e.env;
      d["reward"] = e.reward;
      d["length"] = e.length;
      d["fell"] = e.fell;
      d["failure"] = e.failure ? py::object(py::str(*e.failure)) : py::object(py::none());
      d["metrics"] = py::dict(engine::to_json(e.metrics));
      episodes.append(d);
    }
    py::dict info;
    info["final_observation"] = s.final_obs;
    info["episodes"] = episodes;
    auto flags = [](const std::vector<std::uint8_t>& v) {
      py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
      for (std::size_t i = 0; i < v.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = v[i] != 0;
      return a;
    };
    return py::make_tuple(obs_, Eigen::VectorXd(s.reward), flags(s.terminated), flags(s.truncated), info);
  }

  [[nodiscard]] int size() const { return envs_->size(); }
  [[nodiscard]] int observation_size() const { return envs_->observation_size(); }

 private:
  std::unique_ptr<sim::A1Model> model_;
  std::unique_ptr<rl::A1VectorEnv> envs_;
  RowMatrix obs_;
  std::mutex busy_;
};

}  // namespace

void add_env_bindings(py::module_& m) {
  py::class_<Env>(m, "Env", R"(One A1 learning environment, as `gaitsweep train` steps it.

Env(task="straight" | "rough", observation=None (the task's: joints28 | base37 | full73), action=None (cartesian |
joint), seed=0, **fields): any other keyword sets a field of the environment by name (w_e=0.008,
episode_length=5, friction_min=0.5, ...; see `gaitsweep train --help`).
reset(seed=None) -> obs; step(action) -> (obs, reward, terminated, truncated, info), the Gymnasium
convention. info holds the reward's terms, "failure" and, when the episode ends, "metrics" (the episode
measured as a run).)")
      .def(py::init<const std::string&, const std::optional<std::string>&, const std::optional<std::string>&,
                    std::uint64_t, const py::kwargs&>(),
           py::arg("task") = "straight", py::kw_only(), py::arg("observation") = py::none(),
           py::arg("action") = py::none(), py::arg("seed") = 0)
      .def("reset", &Env::reset, py::arg("seed") = py::none(),
           "Starts an episode (of `seed`, or the next of the environment's own) and returns its first "
           "observation.")
      .def("step", &Env::step, py::arg("action"),
           "One policy step (12 values in [-1, 1], held for action_repeat simulation steps).")
      .def("metrics", &Env::metrics, "The episode so far measured as a run (v_base, cot, ...).")
      .def_property_readonly("observation_size", &Env::observation_size)
      .def_property_readonly("observation_names", &Env::observation_names)
      .def_property_readonly("action_size", [](const Env&) { return rl::kActionSize; });

  py::class_<VecEnv>(m, "VecEnv", R"(n A1 environments stepped together on gaitsweep's threads.

VecEnv(n, task="straight", observation=None, action=None, seed=0, threads=0, **fields). Environment i's
e-th episode has the seed derive_seed(derive_seed(seed, i), e); what it returns does not depend on threads.
reset() -> obs (n x d); step(actions (n x 12)) -> (obs, rewards, terminated, truncated, info); an
environment whose episode ended is reset at once (its last observation is info["final_observation"][i],
its episode in info["episodes"]).)")
      .def(py::init<int, const std::string&, const std::optional<std::string>&,
                    const std::optional<std::string>&, std::uint64_t, int, const py::kwargs&>(),
           py::arg("n"), py::arg("task") = "straight", py::kw_only(), py::arg("observation") = py::none(),
           py::arg("action") = py::none(), py::arg("seed") = 0, py::arg("threads") = 0)
      .def("reset", &VecEnv::reset)
      .def("step", &VecEnv::step, py::arg("actions"))
      .def("__len__", &VecEnv::size)
      .def_property_readonly("observation_size", &VecEnv::observation_size)
      .def_property_readonly("action_size", [](const VecEnv&) { return rl::kActionSize; });
}

}  // namespace gaitsweep::python
