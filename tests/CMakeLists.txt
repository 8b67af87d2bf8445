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

add_executable(mesh_tests
  mesh/test_io.cpp
  mesh/test_surface_check.cpp
  mesh/test_certificate.cpp
)
target_include_directories(mesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mesh_tests PRIVATE tetfront_mesh tetfront_surface tetfront_kernel CGAL::CGAL GTest::gtest_main)
target_compile_definitions(mesh_tests PRIVATE TETFRONT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(mesh_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)

# File-format tests that need outside programs (meshio, gmsh) and the fuzz target.
include(mesh/io_tests.cmake OPTIONAL)
add_subdirectory(volume)

add_executable(pipeline_tests pipeline/test_experiment.cpp)
target_link_libraries(pipeline_tests PRIVATE tetfront_pipeline GTest::gtest_main)
gtest_discover_tests(pipeline_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)

# The command line, end to end.
add_test(NAME cli.run_smoke
         COMMAND tetfront run ${PROJECT_SOURCE_DIR}/experiments/configs/smoke.toml --quiet
                 --out ${CMAKE_BINARY_DIR}/test-results/smoke)
add_test(NAME cli.commands
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.sh $<TARGET_FILE:tetfront>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/io ${CMAKE_BINARY_DIR}/test-results/cli)

add_executable(spatial_tests spatial/test_face_octree.cpp)
target_include_directories(spatial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spatial_tests PRIVATE tetfront_spatial GTest::gtest_main)
gtest_discover_tests(spatial_tests DISCOVERY_TIMEOUT 120)
