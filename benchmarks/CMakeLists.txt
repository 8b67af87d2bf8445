# kernel_bench: tetfront's exact predicates against CGAL's Epick (Google Benchmark, custom main).
add_executable(kernel_bench kernel_bench.cpp)
target_link_libraries(kernel_bench PRIVATE tetfront_kernel CGAL::CGAL benchmark::benchmark)
# Note: CGAL::CGAL adds -frounding-math to the whole translation unit, i.e. to our inline filters
# as well as to CGAL's; kernel_bench.cpp holds both sides so they are compiled identically.
target_compile_options(kernel_bench PRIVATE -Wall -Wextra)
