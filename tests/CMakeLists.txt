# GoogleTest suites. Each binary is discovered test by test, so ctest reports every case.
add_executable(kernel_tests
  kernel/test_predicates.cpp
  kernel/test_intersection.cpp
  kernel/test_construction.cpp
  kernel/test_measures.cpp
)
target_include_directories(kernel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${GMP_INCLUDE_DIR})
target_link_libraries(kernel_tests PRIVATE tetfront_kernel tetfront_kernel_check CGAL::CGAL GTest::gtest_main
                      ${GMPXX_LIB} ${MPFR_LIB} ${GMP_LIB})
gtest_discover_tests(kernel_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
