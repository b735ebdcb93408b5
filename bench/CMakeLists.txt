lfb_require(benchmark libbenchmark-dev)
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE lfb benchmark::benchmark)
target_compile_definitions(bench_step PRIVATE LFB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(peer_ke peer_ke.cpp)
target_link_libraries(peer_ke PRIVATE lfb)
target_compile_definitions(peer_ke PRIVATE LFB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(peer_bed_case peer_bed_case.cpp)
target_link_libraries(peer_bed_case PRIVATE lfb)
target_compile_definitions(peer_bed_case PRIVATE LFB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(relax_bed beds/relax_bed.cpp)
target_link_libraries(relax_bed PRIVATE lfb)
target_compile_definitions(relax_bed PRIVATE LFB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(LFB_TESTS)
  add_test(NAME bench.peer_kinetic_energy
           COMMAND ${CMAKE_COMMAND} -DPEER_KE=$<TARGET_FILE:peer_ke>
                   -DBED_DIR=${CMAKE_SOURCE_DIR}/../shared/peer-bench/data
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_ke.cmake)
  set_tests_properties(bench.peer_kinetic_energy PROPERTIES SKIP_REGULAR_EXPRESSION "skipped" TIMEOUT 300)
  # bench/peer/run.sh on a short N = 201 run; needs lfb and peer_bed_case built.
  add_test(NAME bench.peer_script
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_script.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(bench.peer_script PROPERTIES SKIP_REGULAR_EXPRESSION "skipped" TIMEOUT 300)
endif()
