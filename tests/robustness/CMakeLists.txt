# Robustness regression tests that drive the real commands from a shell (tests/robustness/*.sh).
add_test(NAME robustness.kill_loop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_loop.sh $<TARGET_FILE_DIR:bfsph-solve>
          ${PROJECT_SOURCE_DIR}/geometries 5)
set_tests_properties(robustness.kill_loop PROPERTIES TIMEOUT 120)
