# The SPH(2) discrete operators in the computational plane (ξ, ζ): kernels, neighbour list,
# corrected gradient, SPH(2) second derivatives, transformed (physical) operators, Morris baseline.
add_library(bfsph_operators STATIC
  neighbour_list.cpp
  stencil.cpp
  corrected_gradient.cpp
  sph2_second_derivatives.cpp
  sph2_geometry.cpp
  transformed_operators.cpp
  morris_laplacian.cpp
  adjoint_divergence.cpp
  number_density.cpp
)
target_include_directories(bfsph_operators PUBLIC ${PROJECT_SOURCE_DIR}/solver)
target_link_libraries(bfsph_operators PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
target_compile_options(bfsph_operators PRIVATE ${BFSPH_WARNINGS})
