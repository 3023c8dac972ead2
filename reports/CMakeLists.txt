# reports/: JSON/CSV output, comparison tables, plots.
add_library(gaitsweep_reports
  flatten.cpp
  results_csv.cpp
  summary.cpp
  figure.cpp
  trace_csv.cpp
  trace_plots.cpp
  seed_tables.cpp
  search_report.cpp
  junit.cpp
  candidates.cpp
  convergence_plot.cpp
  search_outputs.cpp
  seed_tables_report.cpp)
target_include_directories(gaitsweep_reports PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_reports PUBLIC gaitsweep_engine PRIVATE PkgConfig::PLPLOT)
