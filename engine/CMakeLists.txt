# engine/: a run joins a scenario, the controller (gaits/) and the simulation (sim/) and measures it; the scheduler
# fans runs over cores; the results log keeps them.

# The seed's gait presets (engine/presets/*.json) and the bench's gait expectations, embedded in the binary.
file(GLOB preset_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/*.json)
gaitsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp gaitsweep::engine embedded_preset_files
                      ${preset_files})
file(GLOB schedule_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schedules/*.json)
gaitsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_schedules.cpp gaitsweep::engine embedded_schedule_files
                      ${schedule_files})
gaitsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_expectations.cpp gaitsweep::engine
                      embedded_expectation_files ${CMAKE_CURRENT_SOURCE_DIR}/bench/gait_expectations.json)

add_library(gaitsweep_engine
  scenario.cpp
  scenario_fields.cpp
  terrain_field.cpp
  params_json.cpp
  presets.cpp
  metrics.cpp
  world_cache.cpp
  cpg_control.cpp
  schedule_json.cpp
  segment_metrics.cpp
  rollout.cpp
  run.cpp
  continuation_store.cpp
  run_result_json.cpp
  records/run_record.cpp
  records/replicate_stats.cpp
  records/candidate_table.cpp
  records/validation.cpp
  records/envelope_cell.cpp
  scenario_json.cpp
  trace.cpp
  scheduler.cpp
  executor.cpp
  bench/throughput.cpp
  bench/gait_checks.cpp
  bench/bench_suite.cpp
  records/results_log.cpp
  folder_lock.cpp
  file_io.cpp
  json_input.cpp
  rl/rewards.cpp
  rl/observation.cpp
  rl/action_space.cpp
  rl/env_config.cpp
  rl/a1_env.cpp
  rl/vec_env.cpp
  rl/learn/advantage.cpp
  rl/learn/learner_settings.cpp
  rl/learn/play_episode.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_schedules.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_expectations.cpp)
target_include_directories(gaitsweep_engine PUBLIC ${GAITSWEEP_SOURCE_DIR})
# Boost.Math (header-only, Debian's libboost-dev): the Student t quantiles of the validation stage's intervals.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(gaitsweep_engine PUBLIC gaitsweep_gaits gaitsweep_sim nlohmann_json::nlohmann_json TBB::tbb
                      PRIVATE Boost::headers)
gaitsweep_precompile(gaitsweep_engine <nlohmann/json.hpp>)

# The MPI executor (Debian's libopenmpi-dev), built when found: gaitsweep search --mpi under mpirun or srun.
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(gaitsweep_engine_mpi mpi/mpi_executor.cpp)
  target_link_libraries(gaitsweep_engine_mpi PUBLIC gaitsweep_engine PRIVATE MPI::MPI_CXX)
  target_compile_definitions(gaitsweep_engine_mpi PUBLIC GAITSWEEP_HAVE_MPI=1)
  message(STATUS "gaitsweep: MPI ${MPI_CXX_VERSION} found; building the MPI executor (search --mpi)")
endif()

# The learners (reinforcement learning, the seed's section III) on Debian's LibTorch, built when found:
# gaitsweep train. Torch stays inside rl/learn/ppo.cpp and rl/learn/sac.cpp (through rl/learn/torch_support.hpp).
if(Torch_FOUND)
  add_library(gaitsweep_learn rl/learn/ppo.cpp rl/learn/sac.cpp rl/learn/training_setup.cpp)
  target_link_libraries(gaitsweep_learn PUBLIC gaitsweep_engine ${TORCH_LIBRARIES})
  target_compile_definitions(gaitsweep_learn PUBLIC GAITSWEEP_HAVE_TORCH=1)
  message(STATUS "gaitsweep: LibTorch ${Torch_VERSION} found; building the learners (gaitsweep train)")
endif()
