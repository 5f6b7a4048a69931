bfsph_add_test(test_postprocess
  test_gauges.cpp
  test_reference_data.cpp
  test_summary.cpp
  test_postprocess_command.cpp)
target_link_libraries(test_postprocess PRIVATE bfsph_postprocess ${VTK_LIBRARIES}
  nlohmann_json::nlohmann_json)
bfsph_runs_commands(test_postprocess preprocess solve postprocess)
