# Volume meshers. compare/: other meshers run on the same inputs for comparison (CGAL Mesh_3).
add_library(tetfront_volume
  compare/common.cpp
  compare/cgal_mesh3.cpp
)
add_library(tetfront::volume ALIAS tetfront_volume)
target_include_directories(tetfront_volume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_volume PUBLIC tetfront_mesh PRIVATE CGAL::CGAL)
target_compile_options(tetfront_volume PRIVATE -Wall -Wextra)

# The advancing front technique.
target_sources(tetfront_volume PRIVATE aft/aft.cpp aft/background_size.cpp)
target_link_libraries(tetfront_volume PUBLIC tetfront_spatial)
