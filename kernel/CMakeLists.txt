# The geometric kernel: predicates, intersection tests, exact constructions, measures.
add_library(tetfront_kernel
  src/predicates.cpp
  src/construction.cpp
  src/measures.cpp
  src/ear_clipping.cpp
)
add_library(tetfront::kernel ALIAS tetfront_kernel)
target_include_directories(tetfront_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${GMP_INCLUDE_DIR} ${MPFR_INCLUDE_DIR})
target_link_libraries(tetfront_kernel PRIVATE ${GMPXX_LIB} ${MPFR_LIB} ${GMP_LIB})
# The error analysis of the filters and the expansion arithmetic assume every operation is
# rounded on its own: no fused multiply-add contraction, no fast-math, for the kernel and for
# every target that includes its inline filters.
target_compile_options(tetfront_kernel PUBLIC -ffp-contract=off -fno-fast-math
                                       PRIVATE -Wall -Wextra -Wpedantic)

# Generators of near-degenerate inputs and exact oracles (CGAL's exact kernel, GMP), shared by
# the tests, `tetfront selftest` and the benchmarks. Not part of the meshing library.
add_library(tetfront_kernel_check check/generators.cpp check/oracle.cpp)
target_include_directories(tetfront_kernel_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tetfront_kernel_check PUBLIC tetfront_kernel PRIVATE CGAL::CGAL ${GMPXX_LIB} ${GMP_LIB})
