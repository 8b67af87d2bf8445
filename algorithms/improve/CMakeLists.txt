# Mesh improvement that keeps the boundary: flips (edge removal, 2-3) and smoothing.
add_library(tetfront_improve src/improve.cpp)
add_library(tetfront::improve ALIAS tetfront_improve)
target_include_directories(tetfront_improve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_improve PUBLIC tetfront_mesh)
target_compile_options(tetfront_improve PRIVATE -Wall -Wextra)
