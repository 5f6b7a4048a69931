# Unit tests of the monitors the time loop calls (solver/monitors), one file per source file.
bfsph_add_test(test_solver_monitors
  test_conservation_monitor.cpp
  test_step_monitors.cpp
)
target_link_libraries(test_solver_monitors PRIVATE bfsph_solver)
