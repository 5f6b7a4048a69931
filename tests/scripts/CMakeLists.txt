# Tests of the Python scripts in scripts/ (unittest, /usr/bin/python3 with numpy and h5py).
find_program(BFSPH_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT BFSPH_PYTHON3)
  find_program(BFSPH_PYTHON3 python3 REQUIRED)
endif()
add_test(NAME scripts.report COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py)
set_tests_properties(scripts.report PROPERTIES TIMEOUT 60)
add_test(NAME scripts.new_case
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_new_case.py $<TARGET_FILE:bfsph-preprocess>)
set_tests_properties(scripts.new_case PROPERTIES TIMEOUT 60)
add_test(NAME scripts.hard_cases
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_hard_cases.py
    $<TARGET_FILE:bfsph-preprocess> $<TARGET_FILE:bfsph-solve> $<TARGET_FILE:bfsph-postprocess>)
set_tests_properties(scripts.hard_cases PROPERTIES TIMEOUT 120)
add_test(NAME scripts.run_cases
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_run_cases.py
    $<TARGET_FILE_DIR:bfsph-solve>)
set_tests_properties(scripts.run_cases PROPERTIES TIMEOUT 300)
add_test(NAME scripts.swe_reference
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_swe_reference.py)
set_tests_properties(scripts.swe_reference PROPERTIES TIMEOUT 60)
add_test(NAME scripts.reference_spread
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_reference_spread.py)
set_tests_properties(scripts.reference_spread PROPERTIES TIMEOUT 60)
add_test(NAME scripts.peer_cadam
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_cadam.py)
set_tests_properties(scripts.peer_cadam PROPERTIES TIMEOUT 60)
add_test(NAME scripts.script_help
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_script_help.py)
set_tests_properties(scripts.script_help PROPERTIES TIMEOUT 300)
add_test(NAME scripts.make_help COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_make_help.py)
set_tests_properties(scripts.make_help PROPERTIES TIMEOUT 60)
add_test(NAME scripts.python_reader
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_reader.py
    $<TARGET_FILE_DIR:bfsph-solve>)
set_tests_properties(scripts.python_reader PROPERTIES TIMEOUT 120)
add_test(NAME scripts.case_format
  COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_case_format.py
    $<TARGET_FILE:bfsph-preprocess>)
set_tests_properties(scripts.case_format PROPERTIES TIMEOUT 60)
add_test(NAME scripts.docs COMMAND ${BFSPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_docs.py)
set_tests_properties(scripts.docs PROPERTIES TIMEOUT 120)
