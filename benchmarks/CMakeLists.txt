# kernel_bench: tetfront's exact predicates against CGAL's Epick (Google Benchmark, custom main).
add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE tetfront_kernel CGAL::CGAL benchmark::benchmark)
# Note: CGAL::CGAL adds -frounding-math to the whole translation unit, i.e. to our inline filters
# as well as to CGAL's; kernel_bench.cpp holds both sides so they are compiled identically.
target_compile_options(kernel_bench PRIVATE -Wall -Wextra)

# aft_bench: mesh_aft (k = 1.2, exact and failsafe) on the gzipped unstructured cube fronts of
# Table 1; m53 and m107 only with TETFRONT_BENCH_LARGE=1. zlib decompresses the fronts.
add_executable(aft_bench aft_bench.cpp)
target_link_libraries(aft_bench PRIVATE tetfront_volume tetfront_mesh tetfront_surface
                                        benchmark::benchmark)
target_compile_definitions(aft_bench PRIVATE
                           TETFRONT_CUBE_FRONTS_DIR="${PROJECT_SOURCE_DIR}/../shared/data/cube-fronts")
target_compile_options(aft_bench PRIVATE -Wall -Wextra)

# delaunay_bench: Delaunay3 against CGAL's Delaunay_triangulation_3 on random points.
add_executable(delaunay_bench delaunay_bench.cpp)
target_link_libraries(delaunay_bench PRIVATE tetfront_volume benchmark::benchmark)
target_compile_options(delaunay_bench PRIVATE -Wall -Wextra)
