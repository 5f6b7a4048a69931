# Stage 3: snapshots -> ParaView files, gauge depths, comparison with measurements, summary, plots.
add_library(bfsph_postprocess STATIC
  vtk_output.cpp
  gauges.cpp
  surface_profile.cpp
  probes.cpp
  reference_data.cpp
  density_check.cpp
  summary.cpp
  plots.cpp
  cavity.cpp
  postprocess.cpp)
target_include_directories(bfsph_postprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bfsph_postprocess PUBLIC bfsph_common bfsph_vtk bfsph_operators
  ${VTK_LIBRARIES})
target_link_libraries(bfsph_postprocess PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(bfsph_postprocess PRIVATE ${BFSPH_WARNINGS})

add_executable(bfsph-postprocess main.cpp)
target_include_directories(bfsph-postprocess PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(bfsph-postprocess PRIVATE bfsph_postprocess)
target_compile_options(bfsph-postprocess PRIVATE ${BFSPH_WARNINGS})
install(TARGETS bfsph-postprocess RUNTIME DESTINATION bin)
