# python/: `import gaitsweep`, thin pybind11 bindings over the libraries (engine, search, reports), built when
# Debian's pybind11-dev, pybind11-json-dev and python3-numpy are found. The package is laid out in the build tree
# as build/python/gaitsweep/, so `PYTHONPATH=build/python python3 -c "import gaitsweep"` works without
# installing; `cmake --install` puts it under GAITSWEEP_PYTHON_INSTALL_DIR.

# Debian's interpreter, whatever python3 comes first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
find_path(GAITSWEEP_PYBIND11_JSON_INCLUDE pybind11_json/pybind11_json.hpp)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND OR NOT pybind11_FOUND OR NOT GAITSWEEP_PYBIND11_JSON_INCLUDE)
  message(STATUS "gaitsweep: the Python module is not built (apt-get install pybind11-dev pybind11-json-dev "
                 "python3-pybind11 python3-numpy)")
  return()
endif()
message(STATUS "gaitsweep: building the Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

set(package_dir ${CMAKE_BINARY_DIR}/python/gaitsweep)
set(GAITSWEEP_PYTHON_INSTALL_DIR lib/python3/dist-packages
    CACHE STRING "where cmake --install puts the gaitsweep package (relative to the prefix)")

# gaitsweep._core: runs, evaluation, searches and the learning environment (no LibTorch).
pybind11_add_module(gaitsweep_core MODULE NO_EXTRAS
  bindings/module.cpp
  bindings/interrupt.cpp
  bindings/run_bindings.cpp
  bindings/search_bindings.cpp
  bindings/env_bindings.cpp)
set_target_properties(gaitsweep_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(gaitsweep_core PRIVATE ${GAITSWEEP_PYBIND11_JSON_INCLUDE})
target_link_libraries(gaitsweep_core PRIVATE gaitsweep_rl gaitsweep_search gaitsweep_reports)
set(modules gaitsweep_core)

# gaitsweep._learn: trained policies (LibTorch), imported only by gaitsweep.load_policy, so that
# `import gaitsweep` does not pay for loading Torch.
if(TARGET gaitsweep_learn)
  pybind11_add_module(gaitsweep_learn_module MODULE NO_EXTRAS bindings/learn_module.cpp)
  set_target_properties(gaitsweep_learn_module PROPERTIES OUTPUT_NAME _learn
                                                          LIBRARY_OUTPUT_DIRECTORY ${package_dir})
  target_link_libraries(gaitsweep_learn_module PRIVATE gaitsweep_learn)
  list(APPEND modules gaitsweep_learn_module)
endif()

# gaitsweep bench --suite search runs Optuna's rows through this package (app/optuna_peer.cpp).
target_compile_definitions(gaitsweep PRIVATE GAITSWEEP_PYTHON_DIR="${CMAKE_BINARY_DIR}/python"
                                             GAITSWEEP_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")
add_dependencies(gaitsweep ${modules})

# The package's Python files, copied beside the modules.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gaitsweep/*.py)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${package_dir}/${name} COPYONLY)
endforeach()

install(TARGETS ${modules} LIBRARY DESTINATION ${GAITSWEEP_PYTHON_INSTALL_DIR}/gaitsweep)
install(FILES ${package_files} DESTINATION ${GAITSWEEP_PYTHON_INSTALL_DIR}/gaitsweep)

# The pytest suites and the examples, one ctest test per file (so ctest -j spreads them).
if(GAITSWEEP_BUILD_TESTS)
  # `pip install ./python` into a venv, reusing this build tree, then imported from outside the sources.
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import setuptools, wheel, venv, pip" RESULT_VARIABLE no_pip
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pip)
    message(STATUS "gaitsweep: python3-venv, -pip, -setuptools or -wheel not found; pip install is not tested")
  else()
    add_test(NAME python.pip_install
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.sh ${CMAKE_SOURCE_DIR}
                     ${CMAKE_BINARY_DIR} ${Python_EXECUTABLE})
    set_tests_properties(python.pip_install PROPERTIES TIMEOUT 900)
  endif()
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET
                  ERROR_QUIET)
  if(no_pytest)
    message(STATUS "gaitsweep: python3-pytest not found; the Python tests are not registered")
    return()
  endif()
  file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(f ${test_files})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GAITSWEEP_CLI=$<TARGET_FILE:gaitsweep>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 900)
  endforeach()
endif()
