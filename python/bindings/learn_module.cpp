// gaitsweep._learn: a trained policy (rl/learn/training_setup.hpp) as a Python callable. A module of
// its own because it links LibTorch, which `import gaitsweep` should not load; gaitsweep.load_policy imports
// it.

#include <filesystem>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl/filesystem.h>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "rl/learn/training_setup.hpp"

namespace py = pybind11;
using gaitsweep::rl::RowMatrix;

namespace {

// The deterministic policy of a training folder: a row of observations in, a row of actions out.
class LoadedPolicy {
 public:
  explicit LoadedPolicy(const std::filesystem::path& dir)
      : folder_(gaitsweep::rl::read_training_folder(dir)) {
    policy_ = gaitsweep::rl::load_folder_policy(folder_.setup, dir);
    observation_size_ = gaitsweep::rl::observation_size(folder_.setup.env.observation);
  }

  // One observation (d values) -> 12 actions; a batch (n x d) -> n x 12.
  py::object call(const RowMatrix& obs) const {
    const bool single = obs.cols() == 1 && obs.rows() == observation_size_;
    const RowMatrix batch = single ? RowMatrix(obs.transpose()) : obs;
    if (batch.cols() != observation_size_)
      throw gaitsweep::engine::ConfigError(
          "observation has " + std::to_string(batch.cols()) + " values per row; this policy (" +
          std::string(gaitsweep::engine::name_of(folder_.setup.env.observation)) + ") expects " +
          std::to_string(observation_size_));
    RowMatrix actions(batch.rows(), gaitsweep::rl::kActionSize);
    {
      py::gil_scoped_release unlocked;
      for (Eigen::Index i = 0; i < batch.rows(); ++i)
        actions.row(i) = policy_(batch.row(i).transpose()).transpose();
    }
    if (single) return py::cast(Eigen::VectorXd(actions.row(0).transpose()));
    return py::cast(actions);
  }

  [[nodiscard]] std::string algorithm() const { return folder_.setup.sac ? "sac" : "ppo"; }
  [[nodiscard]] std::string task() const {
    return std::string(gaitsweep::engine::name_of(folder_.setup.env.task));
  }
  [[nodiscard]] std::string observation() const {
    return std::string(gaitsweep::engine::name_of(folder_.setup.env.observation));
  }
  [[nodiscard]] std::string action() const {
    return std::string(gaitsweep::engine::name_of(folder_.setup.env.action));
  }
  [[nodiscard]] std::uint64_t seed() const { return folder_.seed; }

 private:
  gaitsweep::rl::TrainingFolder folder_;
  gaitsweep::rl::Policy policy_;
  int observation_size_ = 0;
};

}  // namespace

PYBIND11_MODULE(_learn, m) {
  m.doc() = "gaitsweep's trained policies (LibTorch)";
  py::class_<LoadedPolicy>(m, "Policy", "A trained policy: policy(obs) -> action (deterministic).")
      .def(py::init<const std::filesystem::path&>(), py::arg("folder"))
      .def("__call__", &LoadedPolicy::call, py::arg("observation"))
      .def_property_readonly("algorithm", &LoadedPolicy::algorithm)
      .def_property_readonly("task", &LoadedPolicy::task)
      .def_property_readonly("observation", &LoadedPolicy::observation)
      .def_property_readonly("action", &LoadedPolicy::action)
      .def_property_readonly("seed", &LoadedPolicy::seed);
}
