# search/: parameter spaces, samplers, sweeps (resumable, shardable, deterministic), merging shard folders.

file(GLOB preset_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/*.json)
gaitsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_search_presets.cpp gaitsweep::search
                      embedded_search_presets ${preset_files})

gaitsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_search_bench.cpp gaitsweep::search
                      embedded_search_bench_files ${CMAKE_CURRENT_SOURCE_DIR}/bench/pace_both_truth.json
                      ${CMAKE_CURRENT_SOURCE_DIR}/bench/trot_both_hard_truth.json
                      ${CMAKE_CURRENT_SOURCE_DIR}/bench/bound_both_truth.json
                      ${CMAKE_CURRENT_SOURCE_DIR}/bench/bound_both_interior_truth.json)

add_library(gaitsweep_search
  dimension.cpp
  search_spec.cpp
  candidate.cpp
  sampler_registry.cpp
  grid_sampler.cpp
  random_sampler.cpp
  lhs_sampler.cpp
  refine_sampler.cpp
  expansion.cpp
  point_scores.cpp
  shrinkage.cpp
  neighbourhood_shrinkage.cpp
  fall_split.cpp
  race_sampler.cpp
  halving_sampler.cpp
  validation_sampler.cpp
  cmaes.cpp
  cmaes_sampler.cpp
  pareto.cpp
  front.cpp
  front_sampler.cpp
  nsga2_sampler.cpp
  shard.cpp
  search_folder.cpp
  batch_builder.cpp
  sweep.cpp
  merge.cpp
  record_filter.cpp
  search_finished.cpp
  estimate.cpp
  baselines.cpp
  envelope.cpp
  atlas.cpp
  bench/search_bench.cpp
  bench/front_bench.cpp
  bench/peer_result.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_search_bench.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_search_presets.cpp)
target_include_directories(gaitsweep_search PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_search PUBLIC gaitsweep_records)
gaitsweep_precompile(gaitsweep_search <nlohmann/json.hpp>)
target_compile_definitions(gaitsweep_search PRIVATE GAITSWEEP_VERSION="${PROJECT_VERSION}")
