# Volume meshers. compare/: other meshers run on the same inputs for comparison (CGAL Mesh_3,
# Gmsh's Delaunay and HXT, Netgen through nglib, the TetGen program).
#
# Gmsh has no CMake package, and Netgen's CMake config drags in MPI, Python and METIS libraries
# that are not installed: both are found as plain libraries (scripts/install-deps installs them).
# netgen::printmessage_importance (Netgen's verbosity) lives in libmesh.so, beside libnglib.so.
find_library(GMSH_LIB gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(NGLIB nglib PATH_SUFFIXES netgen REQUIRED)
find_library(NGMESH_LIB mesh PATH_SUFFIXES netgen REQUIRED)
find_path(NGLIB_INCLUDE_DIR netgen/nglib.h REQUIRED)

add_library(tetfront_volume
  compare/common.cpp
  compare/cgal_mesh3.cpp
  compare/gmsh_mesher.cpp
  compare/netgen_mesher.cpp
  compare/tetgen_mesher.cpp
)
add_library(tetfront::volume ALIAS tetfront_volume)
target_include_directories(tetfront_volume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(tetfront_volume SYSTEM PRIVATE ${GMSH_INCLUDE_DIR} ${NGLIB_INCLUDE_DIR})
target_link_libraries(tetfront_volume PUBLIC tetfront_mesh tetfront_improve
                      PRIVATE CGAL::CGAL ${GMSH_LIB} ${NGLIB} ${NGMESH_LIB})
target_compile_options(tetfront_volume PRIVATE -Wall -Wextra)

# The advancing front technique.
target_sources(tetfront_volume PRIVATE aft/aft.cpp aft/background_size.cpp)
target_link_libraries(tetfront_volume PUBLIC tetfront_spatial)

# The Delaunay tetrahedralization (Bowyer-Watson on the exact kernel) and CGAL's, the reference;
# the Delaunay method (geometry and boundary conformity recovery) and the AFT + Delaunay pipeline.
target_sources(tetfront_volume PRIVATE delaunay/delaunay.cpp delaunay/delaunay_cgal.cpp
                                       delaunay/recovery.cpp delaunay/conformity.cpp
                                       delaunay/deepest_point.cpp delaunay/delaunay_mesh.cpp)
