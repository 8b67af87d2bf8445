# Spatial search structures: the paper's face octree; spatial sorts for insertion orders.
add_library(tetfront_spatial src/face_octree.cpp src/spatial_sort.cpp)
add_library(tetfront::spatial ALIAS tetfront_spatial)
target_include_directories(tetfront_spatial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_spatial PUBLIC tetfront_kernel)
target_compile_options(tetfront_spatial PRIVATE -Wall -Wextra)
