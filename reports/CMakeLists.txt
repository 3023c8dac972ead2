# reports/: JSON/CSV output, comparison tables, plots, the HTML report and the 3D replay.

# The pages' own stylesheet and scripts (reports/html/), and three.js from Debian's libjs-three for the replay's
# 3D view, embedded at build time: a page fetches nothing.
set(page_sources "")
foreach(asset page.css report.js replay.js)
  string(MAKE_C_IDENTIFIER ${asset} id)
  gaitsweep_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_${id}.cpp gaitsweep::reports embedded_${id}
                       ${CMAKE_CURRENT_SOURCE_DIR}/html/${asset})
  list(APPEND page_sources ${CMAKE_CURRENT_BINARY_DIR}/embedded_${id}.cpp)
endforeach()
find_file(GAITSWEEP_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(GAITSWEEP_THREE_JS)
  gaitsweep_embed_text(${CMAKE_CURRENT_BINARY_DIR}/embedded_three_js.cpp gaitsweep::reports embedded_three_js
                       ${GAITSWEEP_THREE_JS})
  list(APPEND page_sources ${CMAKE_CURRENT_BINARY_DIR}/embedded_three_js.cpp)
else()
  message(STATUS "libjs-three not found: gaitsweep replay is not built (apt-get install libjs-three)")
endif()

add_library(gaitsweep_reports
  flatten.cpp
  results_csv.cpp
  summary.cpp
  envelope_report.cpp
  atlas_report.cpp
  front_report.cpp
  figure.cpp
  trace_csv.cpp
  trace_plots.cpp
  seed_tables.cpp
  search_report.cpp
  junit.cpp
  candidates.cpp
  convergence_plot.cpp
  search_outputs.cpp
  validation_summary.cpp
  range_bounds.cpp
  expansion_report.cpp
  seed_tables_report.cpp
  model_json.cpp
  html_page.cpp
  replay_page.cpp
  html_report.cpp
  training_curves.cpp
  energy_table.cpp
  ${page_sources})
if(GAITSWEEP_THREE_JS)
  target_compile_definitions(gaitsweep_reports PRIVATE GAITSWEEP_HAVE_THREE_JS=1)
endif()
target_include_directories(gaitsweep_reports PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_reports PUBLIC gaitsweep_records PRIVATE PkgConfig::PLPLOT)
gaitsweep_precompile(gaitsweep_reports <nlohmann/json.hpp>)
