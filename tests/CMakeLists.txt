# GoogleTest suites, one file per source file they test, mirroring the source tree.
include(GoogleTest)

# Reference material outside the repository (present on the developers' machines, absent in a user's clone):
# tests that compare against it skip themselves when it is missing.
get_filename_component(GAITSWEEP_SHARED_DIR ${GAITSWEEP_SOURCE_DIR}/../shared ABSOLUTE)

function(gaitsweep_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${GAITSWEEP_TEST_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE GAITSWEEP_SHARED_DIR="${GAITSWEEP_SHARED_DIR}"
                                             GAITSWEEP_SOURCE_DIR="${GAITSWEEP_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # In the checking build the libraries carry libFuzzer's coverage for the fuzz targets; the tests' own code
  # needs none (it only slows their build).
  if(GAITSWEEP_FUZZ)
    target_compile_options(${name} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
  # A suite's files compiled together: most of a test file's build is the headers every test file shares.
  # Off with the precompiled headers, so that -DGAITSWEEP_PCH=OFF still checks each file includes what it uses.
  if(GAITSWEEP_PCH)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endfunction()

set(GAITSWEEP_TEST_LIBS gaitsweep_sim TBB::tbb)
gaitsweep_test(sim_tests sim/a1_model_test.cpp sim/bullet_world_test.cpp sim/physics_world_test.cpp
               sim/self_collision_test.cpp sim/world_factory_test.cpp)
gaitsweep_precompile(sim_tests <gtest/gtest.h>)

set(GAITSWEEP_TEST_LIBS gaitsweep_gaits)
gaitsweep_test(gaits_tests gaits/gait_test.cpp gaits/hopf_test.cpp gaits/foot_mapping_test.cpp
               gaits/leg_kinematics_test.cpp gaits/vmc_test.cpp gaits/gait_params_test.cpp
               gaits/cpg_controller_test.cpp gaits/pd_control_test.cpp gaits/field_test.cpp
               gaits/gait_schedule_test.cpp)
gaitsweep_precompile(gaits_tests <gtest/gtest.h>)

set(GAITSWEEP_TEST_LIBS gaitsweep_engine_bench gaitsweep_rl)
gaitsweep_test(engine_tests engine/enum_names_test.cpp engine/run_test.cpp engine/rollout_test.cpp engine/fixture_test.cpp engine/metrics_test.cpp
               engine/params_json_test.cpp engine/scenario_test.cpp engine/scenario_fields_test.cpp
               engine/records/run_record_test.cpp engine/records/results_log_test.cpp engine/folder_lock_test.cpp engine/scheduler_test.cpp
               engine/world_cache_test.cpp engine/continuation_store_test.cpp engine/file_io_test.cpp engine/json_input_test.cpp
               engine/schedule_json_test.cpp engine/segment_metrics_test.cpp engine/records/envelope_cell_test.cpp
               engine/presets_test.cpp engine/scenario_json_test.cpp engine/terrain_field_test.cpp engine/bench/gait_checks_test.cpp
               engine/records/validation_test.cpp engine/folder_settings_test.cpp)
gaitsweep_precompile(engine_tests <gtest/gtest.h> <nlohmann/json.hpp>)

set(GAITSWEEP_TEST_LIBS gaitsweep_rl)
gaitsweep_test(rl_tests rl/rewards_test.cpp rl/observation_test.cpp rl/action_space_test.cpp rl/a1_env_test.cpp)
gaitsweep_precompile(rl_tests <gtest/gtest.h> <nlohmann/json.hpp>)

set(GAITSWEEP_TEST_LIBS gaitsweep_search gaitsweep_reports gaitsweep_rl)
gaitsweep_test(search_tests search/accepted_lists_test.cpp search/search_spec_test.cpp search/sweep_test.cpp search/halving_continuation_test.cpp search/sampler_contract_test.cpp search/search_finished_test.cpp search/cmaes_test.cpp
               search/envelope_test.cpp search/validation_sampler_test.cpp search/refine_sampler_test.cpp search/expansion_test.cpp
               search/lhs_sampler_test.cpp search/candidate_test.cpp search/shrinkage_test.cpp search/neighbourhood_shrinkage_test.cpp search/fall_split_test.cpp
               search/bench/search_bench_test.cpp search/peer_result_test.cpp search/atlas_test.cpp
               search/pareto_test.cpp search/front_test.cpp search/nsga2_sampler_test.cpp
               search/grid_sampler_test.cpp search/random_sampler_test.cpp search/shard_test.cpp
               search/earlier_stage_test.cpp)
gaitsweep_precompile(search_tests <gtest/gtest.h> <nlohmann/json.hpp>)

set(GAITSWEEP_TEST_LIBS gaitsweep_gaits nlohmann_json::nlohmann_json)
gaitsweep_test(cli_tests app/cli_test.cpp app/run_command_test.cpp app/search_command_test.cpp app/envelope_command_test.cpp
               app/report_command_test.cpp app/tables_command_test.cpp app/bench_command_test.cpp
               app/replay_command_test.cpp app/plot_command_test.cpp app/atlas_command_test.cpp)
target_compile_definitions(cli_tests PRIVATE GAITSWEEP_BIN="$<TARGET_FILE:gaitsweep>")
add_dependencies(cli_tests gaitsweep)
gaitsweep_precompile(cli_tests <gtest/gtest.h> <nlohmann/json.hpp>)

find_package(benchmark QUIET)
if(benchmark_FOUND AND GAITSWEEP_BUILD_BENCHMARKS)
  add_executable(gaitsweep_micro_bench bench/micro_bench.cpp)
  target_link_libraries(gaitsweep_micro_bench PRIVATE gaitsweep_engine benchmark::benchmark)
endif()

set(GAITSWEEP_TEST_LIBS gaitsweep_reports)
gaitsweep_test(reports_tests reports/range_bounds_test.cpp reports/envelope_report_test.cpp
  reports/flatten_test.cpp reports/results_csv_test.cpp reports/summary_test.cpp reports/search_report_test.cpp
  reports/seed_tables_test.cpp reports/trace_plots_test.cpp reports/figure_test.cpp reports/candidates_test.cpp
  reports/validation_summary_test.cpp
  reports/training_curves_test.cpp reports/energy_table_test.cpp reports/atlas_report_test.cpp
  reports/front_report_test.cpp)


add_subdirectory(fuzz)

set(GAITSWEEP_TEST_LIBS nlohmann_json::nlohmann_json)
gaitsweep_test(browser_tests browser/pages_test.cpp)
target_compile_definitions(browser_tests PRIVATE GAITSWEEP_BIN="$<TARGET_FILE:gaitsweep>")
add_dependencies(browser_tests gaitsweep)

set(GAITSWEEP_TEST_LIBS nlohmann_json::nlohmann_json)
gaitsweep_test(mpi_tests app/mpi_test.cpp)
target_compile_definitions(mpi_tests PRIVATE GAITSWEEP_BIN="$<TARGET_FILE:gaitsweep>")
add_dependencies(mpi_tests gaitsweep)

if(TARGET gaitsweep-train)
  set(GAITSWEEP_TEST_LIBS gaitsweep_learn)
  gaitsweep_test(learners_tests rl/learn/learners_test.cpp)
  set(GAITSWEEP_TEST_LIBS gaitsweep_gaits nlohmann_json::nlohmann_json)
  gaitsweep_test(train_tests app/train_test.cpp)
  target_compile_definitions(train_tests PRIVATE GAITSWEEP_BIN="$<TARGET_FILE:gaitsweep>")
  add_dependencies(train_tests gaitsweep gaitsweep-train)
endif()
