# Tests of the solver's own output layer (solver/io).
bfsph_add_test(test_solver_io
  test_progress.cpp
  test_phase_timers.cpp
  test_signals.cpp
  test_solve_log.cpp
)
target_link_libraries(test_solver_io PRIVATE bfsph_solver_io)
target_include_directories(test_solver_io PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
