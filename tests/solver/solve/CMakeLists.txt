# Regression tests that run the real `bfsph-preprocess` and `bfsph-solve` commands.
bfsph_add_test(test_solve_command test_solve_command.cpp)
target_link_libraries(test_solve_command PRIVATE bfsph_solver_io bfsph_common)
target_include_directories(test_solve_command PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_solve_command PRIVATE
  BFSPH_PREPROCESS="$<TARGET_FILE:bfsph-preprocess>"
  BFSPH_SOLVE="$<TARGET_FILE:bfsph-solve>"
  BFSPH_GEOMETRIES="${PROJECT_SOURCE_DIR}/geometries")
add_dependencies(test_solve_command bfsph-preprocess bfsph-solve)

# The lid-driven cavity (closed domain, moving lid, all-Neumann PPE) through all three commands.
bfsph_add_test(test_cavity_command test_cavity_command.cpp)
target_link_libraries(test_cavity_command PRIVATE bfsph_solver_io bfsph_common)
target_include_directories(test_cavity_command PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_cavity_command PRIVATE
  BFSPH_PREPROCESS="$<TARGET_FILE:bfsph-preprocess>"
  BFSPH_SOLVE="$<TARGET_FILE:bfsph-solve>"
  BFSPH_POSTPROCESS="$<TARGET_FILE:bfsph-postprocess>"
  BFSPH_GEOMETRIES="${PROJECT_SOURCE_DIR}/geometries")
add_dependencies(test_cavity_command bfsph-preprocess bfsph-solve bfsph-postprocess)
