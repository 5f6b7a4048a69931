# Code shared by all three stages: case configuration, particle arrays, HDF5 files, the bed spline,
# and the run folder's format (run.h5 with its monitors, snapshots, checkpoint: readers and writers).
add_library(bfsph_common STATIC
  src/case_config.cpp
  src/bottom_spline.cpp
  src/h5_file.cpp
  src/atomic_file.cpp
  src/folder_lock.cpp
  src/case_file.cpp
  src/particles_h5.cpp
  src/run_folder.cpp
  src/timestamp.cpp)
target_include_directories(bfsph_common PUBLIC include ${TOML11_INCLUDE_DIR})
target_include_directories(bfsph_common SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(bfsph_common PUBLIC ${HDF5_C_LIBRARIES} Eigen3::Eigen)
target_compile_options(bfsph_common PRIVATE ${BFSPH_WARNINGS})

# VTK output, for the stages that write pictures' inputs (preprocess, postprocess).
add_library(bfsph_vtk STATIC src/vtk_particles.cpp)
target_include_directories(bfsph_vtk PUBLIC include)
target_link_libraries(bfsph_vtk PUBLIC ${VTK_LIBRARIES})
target_compile_options(bfsph_vtk PRIVATE ${BFSPH_WARNINGS})

# The version and commit, regenerated at every build (the file changes only with them).
set(version_source ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(bfsph_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${version_source} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${version_source}
  COMMENT "bfsph version and commit")
add_library(bfsph_version STATIC ${version_source})
add_dependencies(bfsph_version bfsph_version_source)
target_include_directories(bfsph_version PUBLIC include)
target_link_libraries(bfsph_common PUBLIC bfsph_version)
