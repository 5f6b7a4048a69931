# Regression tests that run the real `bfsph-preprocess` and `bfsph-solve` commands.
bfsph_add_test(test_solve_command test_solve_command.cpp)
target_link_libraries(test_solve_command PRIVATE bfsph_solver_io bfsph_common)
bfsph_runs_commands(test_solve_command preprocess solve)

# The lid-driven cavity (closed domain, moving lid, all-Neumann PPE) through all three commands.
bfsph_add_test(test_cavity_command test_cavity_command.cpp)
target_link_libraries(test_cavity_command PRIVATE bfsph_solver_io bfsph_common)
bfsph_runs_commands(test_cavity_command preprocess solve postprocess)

# Exact answers: a block released on a frictionless incline, a standing wave in a tank.
bfsph_add_test(test_exact_solutions_command test_exact_solutions_command.cpp)
target_link_libraries(test_exact_solutions_command PRIVATE bfsph_solver_io bfsph_common)
bfsph_runs_commands(test_exact_solutions_command preprocess solve)
