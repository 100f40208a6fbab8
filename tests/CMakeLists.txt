find_package(GTest REQUIRED)

add_library(taut_test_support STATIC support/process.cpp)
target_include_directories(taut_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(taut_test_support PUBLIC TAUT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  TAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(taut_test_support PRIVATE taut::warnings)

add_executable(taut-test-peer support/dds_peer.cpp)
target_link_libraries(taut-test-peer PRIVATE taut::runtime taut::dds taut::warnings)

# unit: pure, fast, table-driven.
add_executable(taut_unit_tests
  unit/test_config.cpp
  unit/test_stats.cpp
  unit/test_clock.cpp
  unit/test_process_usage.cpp
  unit/test_soak_report.cpp
  unit/test_data_path.cpp
  unit/test_run_summary.cpp
  unit/test_stall_monitor.cpp
  unit/test_endpoint_counters.cpp
  unit/test_run_db.cpp
  unit/test_supervisor.cpp
  unit/test_args.cpp
  unit/test_reflect.cpp
  unit/test_vehicle_model.cpp
  unit/test_control.cpp
  unit/test_geometry.cpp
  unit/test_sonar_mapping.cpp
  unit/test_evidence_grid.cpp
  unit/test_turns.cpp
  unit/test_planning.cpp
  unit/test_nodes.cpp
  unit/test_vehicle_checkpoint.cpp
  unit/test_harness.cpp
  unit/test_security.cpp)
target_link_libraries(taut_unit_tests PRIVATE taut::harness taut::summaries taut::config taut::util taut::clock taut::dds
  taut::vehicle taut::control taut::geometry taut::scenario taut::sonar taut::mapping
  taut::planning taut::nodes taut::launch taut::status taut::recording taut::analysis
  taut::security taut_test_support GTest::gtest_main taut::warnings)
gtest_discover_tests(taut_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# Another vendor's IDL compiler accepts the data model (Cyclone DDS idlc).
add_test(NAME idl_accepted_by_cyclone_idlc
  COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${PROJECT_SOURCE_DIR}/idl -DOUT_DIR=${CMAKE_BINARY_DIR}/idlc-check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/unit/check_idlc.cmake)
set_tests_properties(idl_accepted_by_cyclone_idlc PROPERTIES LABELS unit)

# component: real DDS between real processes on a test-private domain.
add_executable(taut_component_tests
  component/test_exchange.cpp
  component/test_liveliness.cpp
  component/test_qos_profiles.cpp
  component/test_binaries.cpp
  component/test_monitor_cli.cpp
  component/test_vehicle_autopilot.cpp
  component/test_sonar_modeller.cpp
  component/test_planner.cpp
  component/test_hostile_inputs.cpp)
target_link_libraries(taut_component_tests PRIVATE taut::dds taut::runtime taut::sonar taut::mapping
  taut::polygon_msgs
  taut::scenario taut_test_support
  GTest::gtest_main taut::warnings)
add_dependencies(taut_component_tests taut-test-peer taut taut-sonar taut-modeller taut-planner
  taut-autopilot taut-vehicle)
gtest_discover_tests(taut_component_tests PROPERTIES LABELS component RESOURCE_LOCK dds_host
  DISCOVERY_TIMEOUT 30)

# system: `taut launch` and `taut run` over the five component processes (whole missions).
add_executable(taut_system_tests system/test_system.cpp)
target_link_libraries(taut_system_tests PRIVATE taut_test_support GTest::gtest_main taut::warnings)
add_dependencies(taut_system_tests taut taut-sonar taut-modeller taut-planner taut-autopilot
  taut-vehicle)
# RUN_SERIAL: whole missions at 15 Hz (warp 1 to 4) measure deadlines, nothing runs beside them.
gtest_discover_tests(taut_system_tests PROPERTIES LABELS system RESOURCE_LOCK dds_host RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT 30)

# perf: benchmarks (tools/bench). They report medians and spread; the only verdicts are budgets
# stated beside them (bench_reaction), never a unit test asserting on wall time.
# Google Benchmark and OMPL are the perf tier's alone: tools/bench installs them
# (tools/setup --perf); without them the other tiers build as before.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(taut_bench_codec perf/bench_codec.cpp)
  target_link_libraries(taut_bench_codec PRIVATE taut::dds benchmark::benchmark taut::warnings)
  add_test(NAME bench_codec COMMAND taut_bench_codec --benchmark_repetitions=5
    --benchmark_report_aggregates_only=true --benchmark_min_time=0.2)
  set_tests_properties(bench_codec PROPERTIES LABELS perf)

  add_executable(taut_bench_sonar_mapping perf/bench_sonar_mapping.cpp)
  target_link_libraries(taut_bench_sonar_mapping PRIVATE taut::sonar taut::mapping taut::scenario taut::util
    benchmark::benchmark taut::warnings)
  add_test(NAME bench_sonar_mapping COMMAND taut_bench_sonar_mapping --benchmark_repetitions=3
    --benchmark_report_aggregates_only=true)
  set_tests_properties(bench_sonar_mapping PROPERTIES LABELS perf)

  add_executable(taut_bench_growth perf/bench_growth.cpp)
  target_link_libraries(taut_bench_growth PRIVATE taut::mapping taut::util benchmark::benchmark
    taut::warnings)
  add_test(NAME bench_growth COMMAND taut_bench_growth)
  set_tests_properties(bench_growth PROPERTIES LABELS perf)

  add_executable(taut_bench_planning perf/bench_planning.cpp)
  target_link_libraries(taut_bench_planning PRIVATE taut::planning taut::util benchmark::benchmark
    taut::warnings)
  add_test(NAME bench_planning COMMAND taut_bench_planning)
  set_tests_properties(bench_planning PROPERTIES LABELS perf)

  add_executable(taut_bench_replanning perf/bench_replanning.cpp)
  target_link_libraries(taut_bench_replanning PRIVATE taut::planning taut::util
    benchmark::benchmark taut::warnings)
  add_test(NAME bench_replanning COMMAND taut_bench_replanning)
  set_tests_properties(bench_replanning PROPERTIES LABELS perf)

  # OMPL (benchmark-only dependency) for the comparison with sampling-based planners.
  find_package(ompl QUIET)
  if(ompl_FOUND OR OMPL_FOUND)
    add_executable(taut_bench_ompl perf/bench_ompl.cpp)
    target_include_directories(taut_bench_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(taut_bench_ompl PRIVATE taut::planning taut::vehicle ${OMPL_LIBRARIES}
      benchmark::benchmark taut::warnings)
    add_test(NAME bench_ompl COMMAND taut_bench_ompl)
    set_tests_properties(bench_ompl PROPERTIES LABELS perf)
  endif()
else()
  message(STATUS "perf tier: Google Benchmark not found, benchmarks not built (tools/bench)")
endif()

# component: the monitoring tools across two network namespaces (two "hosts").
add_test(NAME two_hosts_mission
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/system/two_hosts_mission.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(two_hosts_mission PROPERTIES LABELS system RESOURCE_LOCK dds_host RUN_SERIAL TRUE
  TIMEOUT 300)
add_test(NAME two_hosts_monitoring
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/component/two_hosts.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(two_hosts_monitoring PROPERTIES LABELS component RESOURCE_LOCK dds_host
  TIMEOUT 120)

# perf: the chain's reaction over DDS (issue 14's budgets) and the whole system's CPU at warp 1
# (issue 15's): five 60 s runs at warp 1, one whole mission at warp 4; about 8 minutes. Prints each budget's verdict and fails on a miss.
add_test(NAME bench_reaction
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/perf/reaction.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_reaction PROPERTIES LABELS perf RESOURCE_LOCK dds_host RUN_SERIAL TRUE
  TIMEOUT 900)

# perf: the highest warp at which Fig. 6(a) holds its contract (issue 15's budget: warp 10).
add_test(NAME bench_warp
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/perf/warp.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(bench_warp PROPERTIES LABELS perf RESOURCE_LOCK dds_host RUN_SERIAL TRUE
  TIMEOUT 900)

add_subdirectory(fuzz)

# system: an installed tree used from elsewhere (taut run, a downstream find_package(taut)
# project) and the Debian package (file list, Depends, binaries, systemd unit).
add_test(NAME installed_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(installed_tree PROPERTIES LABELS system RESOURCE_LOCK dds_host RUN_SERIAL TRUE
  TIMEOUT 300)
add_test(NAME debian_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(debian_package PROPERTIES LABELS system TIMEOUT 300)
