# Stage 1: bed geometry -> C² spline -> particles in the computational plane.
add_library(bfsph_preprocess STATIC
  bed_profile_table.cpp
  bed_profile_cad.cpp
  geo_script_check.cpp
  bed_smoothing.cpp
  water_regions.cpp
  seeding.cpp
  preprocess.cpp
  # The postprocess's reader of [[reference]] files, so that a malformed one is refused before
  # the solve rather than after it.
  ${PROJECT_SOURCE_DIR}/postprocess/reference_data.cpp)
target_include_directories(bfsph_preprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bfsph_preprocess PRIVATE ${PROJECT_SOURCE_DIR}/postprocess)
target_include_directories(bfsph_preprocess SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(bfsph_preprocess PUBLIC bfsph_common bfsph_vtk
  PRIVATE CGAL::CGAL ${GMSH_LIBRARY})
target_compile_options(bfsph_preprocess PRIVATE ${BFSPH_WARNINGS})

add_executable(bfsph-preprocess main.cpp)
target_include_directories(bfsph-preprocess PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(bfsph-preprocess PRIVATE bfsph_preprocess)
target_compile_options(bfsph-preprocess PRIVATE ${BFSPH_WARNINGS})
install(TARGETS bfsph-preprocess RUNTIME DESTINATION bin)
