# Regression tests with stored results (README.md here): one per case, each the three commands on
# one thread (a few seconds) compared with its results.json.
foreach(case dam_break_flat lid_driven_cavity still_water_bump)
  add_test(NAME regression.${case}
    COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/regression.py check
      $<TARGET_FILE_DIR:bfsph-solve> ${case})
  set_tests_properties(regression.${case} PROPERTIES TIMEOUT 120)
endforeach()
