bfsph_add_test(test_common
  test_atomic_file.cpp
  test_bottom_spline.cpp
  test_case_config.cpp
  test_h5_file.cpp
  test_run_folder.cpp)
target_link_libraries(test_common PRIVATE bfsph_common)
target_include_directories(test_common PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
