# Robustness regression tests that drive the real commands from a shell (tests/robustness/*.sh).
add_test(NAME robustness.kill_loop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_loop.sh $<TARGET_FILE_DIR:bfsph-solve>
          ${PROJECT_SOURCE_DIR}/geometries 5)
set_tests_properties(robustness.kill_loop PROPERTIES TIMEOUT 120)

bfsph_add_test(test_robustness test_robustness_commands.cpp)
target_link_libraries(test_robustness PRIVATE bfsph_solver_io bfsph_common)
target_include_directories(test_robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_robustness PRIVATE
  BFSPH_PREPROCESS="$<TARGET_FILE:bfsph-preprocess>"
  BFSPH_SOLVE="$<TARGET_FILE:bfsph-solve>"
  BFSPH_POSTPROCESS="$<TARGET_FILE:bfsph-postprocess>"
  BFSPH_GEOMETRIES="${PROJECT_SOURCE_DIR}/geometries")
add_dependencies(test_robustness bfsph-preprocess bfsph-solve bfsph-postprocess)
