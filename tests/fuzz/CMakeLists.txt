# Fuzz targets for everything that reads outside input: the search spec, the results log, the trace CSV, the
# URDF, a gait schedule, an envelope's levels.jsonl and an atlas's cells.jsonl. Each target is built twice:
#   NAME_replay  always: ctest runs it over corpus/NAME (the seed inputs and every crash input ever found),
#                so a fixed defect stays fixed in every build;
#   NAME_fuzz    with GAITSWEEP_FUZZ (clang, libFuzzer): .ci/sanitize.sh runs each for a bounded time.
set(fuzz_libs_search_spec gaitsweep_search)
set(fuzz_libs_results_log gaitsweep_records)
set(fuzz_libs_trace_csv gaitsweep_reports)
set(fuzz_libs_urdf gaitsweep_sim)
set(fuzz_libs_schedule gaitsweep_engine)
set(fuzz_libs_envelope_levels gaitsweep_search)
set(fuzz_libs_atlas_lines gaitsweep_search gaitsweep_reports)

foreach(target search_spec results_log trace_csv urdf schedule envelope_levels atlas_lines)
  add_executable(${target}_replay ${target}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${fuzz_libs_${target}})
  add_test(NAME Fuzz.${target}_corpus COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(GAITSWEEP_FUZZ)
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    target_link_libraries(${target}_fuzz PRIVATE ${fuzz_libs_${target}})
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
