# Fuzz targets: every file loader (fuzz_config) and every sample decoder and validator
# (fuzz_samples). With TAUT_FUZZ (tools/fuzz: clang-14, libFuzzer, ASan and UBSan) they are
# fuzzers; in the normal build each replays its committed corpus (unit tier), so an input
# that once crashed stays a test.
set(fuzz_config_libs taut::nodes taut::launch taut::scenario taut::config)
set(fuzz_samples_libs taut::dds)
foreach(target config samples)
  if(TAUT_FUZZ)
    add_executable(taut_fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(taut_fuzz_${target} PRIVATE ${fuzz_${target}_libs})
    target_link_options(taut_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(taut_fuzz_${target}_replay fuzz_${target}.cpp replay_main.cpp)
    target_link_libraries(taut_fuzz_${target}_replay PRIVATE ${fuzz_${target}_libs} taut::warnings)
    add_test(NAME fuzz_${target}_corpus
      COMMAND taut_fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_${target}_corpus PROPERTIES LABELS unit RESOURCE_GROUPS cpu:100
      TIMEOUT 120)
  endif()
endforeach()
if(NOT TAUT_FUZZ)
  add_executable(taut_fuzz_make_seeds make_seeds.cpp)
  target_link_libraries(taut_fuzz_make_seeds PRIVATE taut::dds taut::warnings)
endif()
