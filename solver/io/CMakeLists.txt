# The solver's own output layer: solve.log, the progress line, phase timers, peak memory and the
# stop-signal flag (the run folder's files are bfsph_common's, bfsph/run_folder.hpp).
add_library(bfsph_solver_io STATIC
  progress.cpp
  phase_timers.cpp
  signals.cpp
  solve_log.cpp
  peak_memory.cpp
)
target_include_directories(bfsph_solver_io PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(bfsph_solver_io PUBLIC bfsph_common)
target_compile_options(bfsph_solver_io PRIVATE ${BFSPH_WARNINGS})
