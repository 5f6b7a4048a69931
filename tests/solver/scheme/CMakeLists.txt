# Unit tests of the stabilized-ISPH sub-steps (solver/scheme), one file per source file.
bfsph_add_test(test_solver_scheme
  test_time_step_size.cpp
  test_bed_friction.cpp
  test_bed_contact.cpp
  test_particle_motion.cpp
  test_pair_collision.cpp
  test_wall_boundary.cpp
  test_assemble_ppe.cpp
  test_free_surface.cpp
  test_solve_ppe.cpp
  test_closed_domain_ppe.cpp
  test_corrector.cpp
  test_mechanical_energy.cpp
  test_predictor.cpp
  test_particle_shifting.cpp
  test_cell_order.cpp
)
target_link_libraries(test_solver_scheme PRIVATE bfsph_solver)
target_include_directories(test_solver_scheme PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR})
