# Surface sources: built-in analytic surfaces (more to come: 2D AFT, CSG, CAD, remeshing).
add_library(tetfront_surface src/builtin.cpp)
add_library(tetfront::surface ALIAS tetfront_surface)
target_include_directories(tetfront_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_surface PUBLIC tetfront_mesh)
target_compile_options(tetfront_surface PRIVATE -Wall -Wextra)
