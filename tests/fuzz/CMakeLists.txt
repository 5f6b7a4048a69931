# libFuzzer harnesses for the parsers of user-written text (opt-in: `make fuzz`, not `make test`).
# A project of its own, built with clang++ -fsanitize=fuzzer,address,undefined from the few sources
# each parser needs, so the instrumented build does not drag in CGAL, VTK and the solver.
cmake_minimum_required(VERSION 3.25)
project(bfsph_fuzz LANGUAGES CXX)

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

# bed_profile_table.cpp also holds read_bed_profile, which calls the CAD reader: link it and gmsh.
add_executable(fuzz_bed_profile_table fuzz_bed_profile_table.cpp
  ${root}/preprocess/bed_profile_table.cpp ${root}/preprocess/bed_profile_cad.cpp)
target_include_directories(fuzz_bed_profile_table PRIVATE ${root}/preprocess ${root}/common/include)
target_include_directories(fuzz_bed_profile_table SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(fuzz_bed_profile_table PRIVATE ${GMSH_LIBRARY})

foreach(t fuzz_case_config fuzz_bed_profile_table)
  target_compile_options(${t} PRIVATE ${fuzz_flags})
  target_link_options(${t} PRIVATE ${fuzz_flags})
endforeach()
