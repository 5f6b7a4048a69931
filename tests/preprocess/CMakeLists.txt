bfsph_add_test(test_preprocess
  test_bed_import.cpp
  test_bed_smoothing.cpp
  test_seeding.cpp
  test_preprocess_command.cpp)
target_link_libraries(test_preprocess PRIVATE bfsph_preprocess ${VTK_LIBRARIES} ${GMSH_LIBRARY})
target_include_directories(test_preprocess SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
bfsph_runs_commands(test_preprocess preprocess)
