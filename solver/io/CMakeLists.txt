# The solver's output and restart layer: run.h5, snapshots, checkpoint, solve.log, progress line,
# phase timers and the stop-signal flag.
add_library(bfsph_solver_io STATIC
  run_files.cpp
  progress.cpp
  phase_timers.cpp
  signals.cpp
  solve_log.cpp
  timestamp.cpp
  peak_memory.cpp
)
target_include_directories(bfsph_solver_io PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(bfsph_solver_io PUBLIC bfsph_common)
target_compile_options(bfsph_solver_io PRIVATE ${BFSPH_WARNINGS})
