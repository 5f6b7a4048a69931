# Tests mirror the source tree.
function(bfsph_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${BFSPH_WARNINGS})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# A test that runs the real commands: bfsph_runs_commands(<test> preprocess [solve] [postprocess])
# gives it BFSPH_<COMMAND> (each binary's path) and BFSPH_GEOMETRIES, the shared helpers of
# tests/support, and builds those commands first.
function(bfsph_runs_commands name)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE BFSPH_GEOMETRIES="${PROJECT_SOURCE_DIR}/geometries")
  foreach(command ${ARGN})
    string(TOUPPER ${command} upper)
    target_compile_definitions(${name} PRIVATE BFSPH_${upper}="$<TARGET_FILE:bfsph-${command}>")
    add_dependencies(${name} bfsph-${command})
  endforeach()
endfunction()

add_subdirectory(common)
add_subdirectory(preprocess)
add_subdirectory(solver)
add_subdirectory(postprocess)
add_subdirectory(robustness)
add_subdirectory(scripts)
add_subdirectory(regression)  # after scripts, which finds BFSPH_PYTHON3

# scripts/bench.py (`make bench`): its parsing and target logic, without running the solver.
add_test(NAME bench_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_bench.py)
