// gaitsweep._core: the engine as a Python module. Bad input raises ValueError with the CLI's message (every
// ConfigError is a std::invalid_argument, which pybind11 maps to ValueError).

#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "gaitsweep: headless A1 simulations, their metrics, searches and the learning environment";
  gaitsweep::python::add_run_bindings(m);
  gaitsweep::python::add_search_bindings(m);
  gaitsweep::python::add_env_bindings(m);
}
