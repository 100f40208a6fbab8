# What a run's recording says: its summary (outcome, clearance, deadline misses, the chain's
# reaction, CPU), process usage over a soak, soak tables and the plots (as Figs. 6 and 7).
# Reads recordings and decodes their CDR, so it links the generated types: DDS side.
add_library(taut_summaries STATIC run_analysis.cpp run_plots.cpp process_usage.cpp
  soak_report.cpp)
add_library(taut::summaries ALIAS taut_summaries)
target_include_directories(taut_summaries PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(taut_summaries PUBLIC taut::analysis taut::recording taut::dds taut::plot
  taut::scenario taut::config taut::geometry taut::util PRIVATE taut::warnings)
