# The Vulkan-free ISD math core: SH evaluation and projection, the anisotropic Gaussian kernel,
# the shared direction set, the rotated-zonal decomposition and its table, CPU references.
# No file I/O and no GPU: everything here is testable alone (tests/sh).
add_library(isd_sh STATIC
  frame.cpp
  quadrature.cpp
  sh_eval.cpp
  window.cpp
  sh_coefficients.cpp
  sh_projection.cpp
  linear_algebra.cpp
  directions.cpp
  mirror_pairs.cpp
  kernel.cpp
  decomposition.cpp
  decomposition_table.cpp
  reference.cpp
  adaptive_paths.cpp
  residual_share.cpp
)
target_link_libraries(isd_sh PUBLIC isd_core PRIVATE Threads::Threads)
target_include_directories(isd_sh PUBLIC ${CMAKE_SOURCE_DIR}/src)
