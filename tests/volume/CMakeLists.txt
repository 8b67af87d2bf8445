# Volume mesher tests.
add_executable(volume_tests test_aft.cpp
  test_background_size.cpp
  test_vertex_faces.cpp
  test_query_ball.cpp
  test_stars.cpp
  test_cgal_mesh3.cpp
  test_delaunay.cpp
  test_delaunay_mesh.cpp
  test_recovery.cpp
  test_improve.cpp
  test_compare_meshers.cpp
  test_compare_common.cpp
)
target_include_directories(volume_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${PROJECT_SOURCE_DIR}/algorithms/volume/aft
                           ${PROJECT_SOURCE_DIR}/algorithms/volume/delaunay
                           ${PROJECT_SOURCE_DIR}/algorithms/volume/compare)
target_link_libraries(volume_tests PRIVATE tetfront_volume tetfront_surface tetfront_mesh CGAL::CGAL GTest::gtest_main)
target_compile_options(volume_tests PRIVATE -Wall -Wextra)
target_compile_definitions(volume_tests PRIVATE TETFRONT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(volume_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
