# Tests of the SPH(2) operator library (solver/operators).
bfsph_add_test(test_solver_operators
  test_kernels.cpp
  test_neighbour_list.cpp
  test_sph2_exactness.cpp
  test_transformed_operators.cpp
  test_fallback.cpp
  test_convergence.cpp
  test_adjoint_divergence.cpp
  test_rewritten_buffer.cpp
  test_number_density.cpp
)
target_link_libraries(test_solver_operators PRIVATE bfsph_operators)
# A scheme-like particle layout (walls, dummies, fluid) for the number density.
target_include_directories(test_solver_operators PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scheme)
add_subdirectory(io)
add_subdirectory(scheme)
add_subdirectory(solve)
add_subdirectory(monitors)
