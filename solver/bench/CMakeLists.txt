# bfsph-bench-operators: convergence and throughput of the SPH(2) operators (reports/operators.md).
add_executable(bfsph-bench-operators bench_operators.cpp)
target_include_directories(bfsph-bench-operators PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(bfsph-bench-operators PRIVATE bfsph_operators bfsph_common
  nlohmann_json::nlohmann_json)
target_compile_options(bfsph-bench-operators PRIVATE ${BFSPH_WARNINGS})
install(TARGETS bfsph-bench-operators RUNTIME DESTINATION bin)
