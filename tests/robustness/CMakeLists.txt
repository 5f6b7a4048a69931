# Robustness regression tests that drive the real commands from a shell (tests/robustness/*.sh).
add_test(NAME robustness.kill_loop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_loop.sh $<TARGET_FILE_DIR:bfsph-solve>
          ${PROJECT_SOURCE_DIR}/geometries 5)
set_tests_properties(robustness.kill_loop PROPERTIES TIMEOUT 120)

bfsph_add_test(test_robustness test_robustness_commands.cpp)
target_link_libraries(test_robustness PRIVATE bfsph_solver_io bfsph_common)
bfsph_runs_commands(test_robustness preprocess solve postprocess)

add_test(NAME robustness.postprocess_while_running
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/postprocess_while_running.sh
          $<TARGET_FILE_DIR:bfsph-solve> ${PROJECT_SOURCE_DIR}/geometries)
set_tests_properties(robustness.postprocess_while_running PROPERTIES TIMEOUT 120)

add_test(NAME robustness.full_filesystem
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_filesystem.sh
          $<TARGET_FILE_DIR:bfsph-solve> ${PROJECT_SOURCE_DIR}/geometries)
set_tests_properties(robustness.full_filesystem PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
