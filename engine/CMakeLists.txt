# engine/: a run joins a scenario, the controller (gaits/) and the simulation (sim/) and measures it; the scheduler
# and executors fan runs over cores and machines. Three libraries: the run core (gaitsweep_engine), the records a
# search or envelope folder holds (gaitsweep_records, records/), below search/ and reports/; and the bench suites that
# measure the run core (gaitsweep_engine_bench, bench/).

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
  scenario_json.cpp
  trace.cpp
  scheduler.cpp
  executor.cpp
  folder_lock.cpp
  folder_settings.cpp
  file_io.cpp
  json_input.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_presets.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_schedules.cpp)
target_include_directories(gaitsweep_engine PUBLIC ${GAITSWEEP_SOURCE_DIR})
# Boost.Math (header-only, Debian's libboost-dev): the Student t quantiles of the validation stage's intervals.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(gaitsweep_engine PUBLIC gaitsweep_gaits gaitsweep_sim nlohmann_json::nlohmann_json TBB::tbb)
gaitsweep_precompile(gaitsweep_engine <nlohmann/json.hpp>)

# The records: what a search or envelope folder holds (runs, replicate statistics, candidates, the validation),
# typed, each with its one JSON conversion. search/ writes them, reports/ reads them.
add_library(gaitsweep_records records/run_record.cpp records/replicate_stats.cpp records/candidate_table.cpp
                              records/validation.cpp records/envelope_cell.cpp records/atlas_cell.cpp records/front.cpp
                              records/results_log.cpp)
target_link_libraries(gaitsweep_records PUBLIC gaitsweep_engine PRIVATE Boost::headers)
gaitsweep_precompile(gaitsweep_records <nlohmann/json.hpp>)

# The bench suites of the run core (gaitsweep bench --suite throughput | gaits | backends).
add_library(gaitsweep_engine_bench bench/throughput.cpp bench/gait_checks.cpp bench/bench_suite.cpp
                                   ${CMAKE_CURRENT_BINARY_DIR}/embedded_expectations.cpp)
target_link_libraries(gaitsweep_engine_bench PUBLIC gaitsweep_engine gaitsweep_records)
gaitsweep_precompile(gaitsweep_engine_bench <nlohmann/json.hpp>)

# The MPI executor (Debian's libopenmpi-dev), built when found: gaitsweep search --mpi under mpirun or srun.
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(gaitsweep_engine_mpi mpi/mpi_executor.cpp)
  target_link_libraries(gaitsweep_engine_mpi PUBLIC gaitsweep_engine PRIVATE MPI::MPI_CXX)
  target_compile_definitions(gaitsweep_engine_mpi PUBLIC GAITSWEEP_HAVE_MPI=1)
  message(STATUS "gaitsweep: MPI ${MPI_CXX_VERSION} found; building the MPI executor (search --mpi)")
endif()

