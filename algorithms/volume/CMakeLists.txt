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
  compare/peers.cpp
  compare/tetgen_mesher.cpp
)
add_library(tetfront::volume ALIAS tetfront_volume)
target_include_directories(tetfront_volume PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tetfront_volume PUBLIC tetfront_mesh tetfront_improve
                      PRIVATE CGAL::CGAL Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(tetfront_volume PRIVATE -Wall -Wextra)

# Gmsh and Netgen in a plugin loaded on first use (compare/peers.hpp): linked into the programs,
# their hundred libraries cost every start some 250 ms. The plugin uses tetfront's headers but
# none of its libraries (--no-undefined checks that), so no tetfront state exists twice.
add_library(tetfront_peers MODULE compare/gmsh_peer.cpp compare/netgen_peer.cpp
                                  compare/peers_plugin.cpp)
target_include_directories(tetfront_peers PRIVATE
  $<TARGET_PROPERTY:tetfront_volume,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:tetfront_mesh,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:tetfront_kernel,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(tetfront_peers SYSTEM PRIVATE ${GMSH_INCLUDE_DIR} ${NGLIB_INCLUDE_DIR})
target_link_libraries(tetfront_peers PRIVATE ${GMSH_LIB} ${NGLIB} ${NGMESH_LIB})
target_link_options(tetfront_peers PRIVATE -Wl,--no-undefined)
target_compile_options(tetfront_peers PRIVATE -Wall -Wextra)
set_target_properties(tetfront_peers PROPERTIES PREFIX "lib" OUTPUT_NAME tetfront_peers)
target_compile_definitions(tetfront_volume PRIVATE
                           TETFRONT_PEERS_PLUGIN="$<TARGET_FILE:tetfront_peers>")
add_dependencies(tetfront_volume tetfront_peers)

# The advancing front technique.
target_sources(tetfront_volume PRIVATE aft/aft.cpp aft/aft_stats.cpp aft/background_size.cpp aft/stars.cpp)
target_link_libraries(tetfront_volume PUBLIC tetfront_spatial)

# The Delaunay tetrahedralization (Bowyer-Watson on the exact kernel) and CGAL's, the reference;
# the Delaunay method (geometry and boundary conformity recovery) and the AFT + Delaunay pipeline.
target_sources(tetfront_volume PRIVATE delaunay/delaunay.cpp delaunay/delaunay_cgal.cpp
                                       delaunay/recovery.cpp delaunay/conformity.cpp
                                       delaunay/deepest_point.cpp delaunay/placement.cpp
                                       delaunay/delaunay_mesh.cpp)
