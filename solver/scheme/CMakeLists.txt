# The stabilized ISPH time step, one sub-step per file (docs/method.md), and the time loop.
add_library(bfsph_solver STATIC
  bed_at_particles.cpp
  free_surface.cpp
  wall_boundary.cpp
  bed_friction.cpp
  predictor.cpp
  assemble_ppe.cpp
  ilu0_preconditioner.cpp
  boomeramg_preconditioner.cpp
  solve_ppe.cpp
  closed_domain_ppe.cpp
  cell_order.cpp
  corrector.cpp
  bed_contact.cpp
  pair_collision.cpp
  particle_shifting.cpp
  particle_motion.cpp
  time_step_size.cpp
  blow_up_guard.cpp
  mechanical_energy.cpp
  ../monitors/step_monitors.cpp
  ../monitors/conservation_monitor.cpp
  ../solver.cpp)
target_include_directories(bfsph_solver PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_include_directories(bfsph_solver SYSTEM PUBLIC ${UMFPACK_INCLUDE_DIR})
target_include_directories(bfsph_solver SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(bfsph_solver PUBLIC bfsph_operators bfsph_solver_io bfsph_common
  ${UMFPACK_LIBRARY} ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${HYPRE_LIBRARY} MPI::MPI_C)
target_compile_options(bfsph_solver PRIVATE ${BFSPH_WARNINGS})

add_executable(bfsph-solve ../main.cpp)
target_include_directories(bfsph-solve PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(bfsph-solve PRIVATE bfsph_solver)
target_compile_options(bfsph-solve PRIVATE ${BFSPH_WARNINGS})
install(TARGETS bfsph-solve RUNTIME DESTINATION bin)
