# GoogleTest suites. Each binary is discovered test by test, so ctest reports every case.
add_executable(kernel_tests
  kernel/test_predicates.cpp
  kernel/test_intersection.cpp
  kernel/test_construction.cpp
  kernel/test_measures.cpp
  kernel/test_polygon_triangulation.cpp
)
target_include_directories(kernel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${GMP_INCLUDE_DIR})
target_link_libraries(kernel_tests PRIVATE tetfront_kernel tetfront_kernel_check CGAL::CGAL GTest::gtest_main
                      ${GMPXX_LIB} ${MPFR_LIB} ${GMP_LIB})
gtest_discover_tests(kernel_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)

add_executable(mesh_tests
  mesh/test_io.cpp
  mesh/test_surface_check.cpp
  mesh/test_certificate.cpp
  mesh/test_face_map.cpp
  mesh/test_atomic_file.cpp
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
add_test(NAME cli.check_mesh
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mesh_tests.sh $<TARGET_FILE:tetfront>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-results/check_mesh)
add_test(NAME cli.transform_corpus
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/transform_corpus_tests.sh $<TARGET_FILE:tetfront>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-results/transform_corpus)

add_executable(spatial_tests spatial/test_face_octree.cpp)
target_include_directories(spatial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spatial_tests PRIVATE tetfront_spatial GTest::gtest_main)
gtest_discover_tests(spatial_tests DISCOVERY_TIMEOUT 120)

# The model corpus: every valid model that scripts/fetch-corpus downloaded from Debian's archive,
# meshed with aft+delaunay and checked by scripts/check-mesh.py (see results/corpus/README.md).
# Off by default, so that the default suite needs no download and stays quick; with
# -DTETFRONT_CORPUS=ON the test `corpus` runs scripts/corpus-test on the corpus in
# TETFRONT_CORPUS_DIR (empty: the script's default, ~/.cache/tetfront/corpus). A corpus that was
# never fetched fails the test with a message to run scripts/fetch-corpus; it is not skipped.
# Results go to the build folder, not to the committed results/corpus/.
option(TETFRONT_CORPUS "Register the ctest test 'corpus' (needs scripts/fetch-corpus first)" OFF)
set(TETFRONT_CORPUS_DIR "" CACHE PATH "The corpus folder of scripts/fetch-corpus (empty: its default)")
if(TETFRONT_CORPUS)
  set(_corpus_args --quiet --out ${CMAKE_BINARY_DIR}/test-results/corpus/corpus.tsv)
  if(TETFRONT_CORPUS_DIR)
    list(APPEND _corpus_args ${TETFRONT_CORPUS_DIR})
  endif()
  add_test(NAME corpus COMMAND ${PROJECT_SOURCE_DIR}/scripts/corpus-test ${_corpus_args})
  # The binary of this build, whatever TETFRONT says in the caller's environment. One model at a
  # time, alone: the timeouts per model assume a machine that is not also running other tests.
  set_tests_properties(corpus PROPERTIES ENVIRONMENT "TETFRONT=$<TARGET_FILE:tetfront>"
                                         RUN_SERIAL TRUE TIMEOUT 3600)
endif()
