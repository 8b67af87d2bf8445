# Mesh data: triangle soups and fronts, SurfaceMesh (OpenMesh), TetMesh, file formats, surface
# checks and the validity certificate.
add_library(tetfront_mesh
  src/surface_mesh.cpp
  src/tet_mesh.cpp
  src/io_read.cpp
  src/io_polygon.cpp
  src/io_write.cpp
  src/surface_check.cpp
  src/certificate.cpp
  src/atomic_file.cpp
)
add_library(tetfront::mesh ALIAS tetfront_mesh)
target_include_directories(tetfront_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_mesh PUBLIC tetfront_kernel OpenMeshCore PRIVATE CGAL::CGAL ZLIB::ZLIB)
target_compile_options(tetfront_mesh PRIVATE -Wall -Wextra)
