# libFuzzer harnesses for the parsers of user-written text (opt-in: `make fuzz`, not `make test`).
# A project of its own, built with clang++ -fsanitize=fuzzer,address,undefined from the few sources
# each parser needs, so the instrumented build does not drag in CGAL, VTK and the solver.
cmake_minimum_required(VERSION 3.25)
project(bfsph_fuzz LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang++ (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_path(TOML11_INCLUDE_DIR toml.hpp REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)

add_executable(fuzz_case_config fuzz_case_config.cpp ${root}/common/src/case_config.cpp)
target_include_directories(fuzz_case_config PRIVATE ${root}/common/include ${TOML11_INCLUDE_DIR})

# The bed readers: bed_profile_table.cpp also holds read_bed_profile, which calls the CAD reader,
# so both link it and gmsh. fuzz_bed_profile_cad: models that gmsh builds from the input (gmsh
# itself is not instrumented).
foreach(t fuzz_bed_profile_table fuzz_bed_profile_cad)
  add_executable(${t} ${t}.cpp ${root}/preprocess/bed_profile_table.cpp
    ${root}/preprocess/bed_profile_cad.cpp ${root}/preprocess/geo_script_check.cpp)
  target_include_directories(${t} PRIVATE ${root}/preprocess ${root}/common/include)
  target_include_directories(${t} SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
  target_link_libraries(${t} PRIVATE ${GMSH_LIBRARY})
endforeach()

# The HDF5 readers: the common file layer with the run folder's files, with the HDF5 and Eigen
# they use.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# run.h5 records the version and commit (cmake/write_version.cmake, as in the main build).
set(version_source ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(fuzz_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${root} -DVERSION=fuzz -DOUT=${version_source}
          -P ${root}/cmake/write_version.cmake
  BYPRODUCTS ${version_source})
add_executable(fuzz_h5_readers fuzz_h5_readers.cpp ${version_source}
  ${root}/common/src/case_config.cpp ${root}/common/src/bottom_spline.cpp
  ${root}/common/src/h5_file.cpp ${root}/common/src/atomic_file.cpp
  ${root}/common/src/case_file.cpp ${root}/common/src/particles_h5.cpp
  ${root}/common/src/run_folder.cpp ${root}/common/src/timestamp.cpp)
target_include_directories(fuzz_h5_readers PRIVATE ${root}/common/include
  ${TOML11_INCLUDE_DIR})
target_include_directories(fuzz_h5_readers SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fuzz_h5_readers PRIVATE ${HDF5_C_LIBRARIES} Eigen3::Eigen)
add_dependencies(fuzz_h5_readers fuzz_version_source)

foreach(t fuzz_case_config fuzz_bed_profile_table fuzz_bed_profile_cad fuzz_h5_readers)
  target_compile_options(${t} PRIVATE ${fuzz_flags})
  target_link_options(${t} PRIVATE ${fuzz_flags})
endforeach()
