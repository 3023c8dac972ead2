# app/: the gaitsweep command (and gaitsweep-train), the application on top: the one folder that sees every
# other, and that none includes. Both executables land at the build folder's top (build/gaitsweep), side by side, as
# `gaitsweep train` runs gaitsweep-train from beside itself.
add_executable(gaitsweep
  main.cpp
  run_app.cpp
  commands.hpp
  interrupt.cpp
  run_command.cpp
  search_command.cpp
  merge_command.cpp
  bench_command.cpp
  bench_search_suite.cpp
  bench_throughput_suite.cpp
  bench_gait_suite.cpp
  optuna_peer.cpp
  plot_command.cpp
  report_command.cpp
  tables_command.cpp
  replay_command.cpp
  envelope_command.cpp
  atlas_command.cpp
  train_forwarder.cpp)
target_link_libraries(gaitsweep PRIVATE gaitsweep_engine_bench gaitsweep_search gaitsweep_reports)
set_target_properties(gaitsweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(TARGET CLI11::CLI11)
  target_link_libraries(gaitsweep PRIVATE CLI11::CLI11)
endif()
gaitsweep_precompile(gaitsweep <nlohmann/json.hpp> <CLI/CLI.hpp>)

if(TARGET gaitsweep_engine_mpi)
  target_link_libraries(gaitsweep PRIVATE gaitsweep_engine_mpi)
endif()

# gaitsweep-train: the learners (LibTorch) in an executable of their own, so that loading Torch (~0.5 s) is
# paid by a training only; gaitsweep train runs it from beside itself.
if(TARGET gaitsweep_learn)
  add_executable(gaitsweep-train train_main.cpp run_app.cpp interrupt.cpp train_command.cpp eval_command.cpp
                                 rl_bench_command.cpp)
  target_link_libraries(gaitsweep-train PRIVATE gaitsweep_learn gaitsweep_reports)
  set_target_properties(gaitsweep-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  if(TARGET CLI11::CLI11)
    target_link_libraries(gaitsweep-train PRIVATE CLI11::CLI11)
  endif()
  gaitsweep_precompile(gaitsweep-train <nlohmann/json.hpp> <CLI/CLI.hpp>)
  add_dependencies(gaitsweep gaitsweep-train)
endif()
