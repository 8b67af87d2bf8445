// Built-in analytic surfaces for experiments and tests: the paper's structured cube and a
// subdivided icosahedron.
#pragma once

#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

/// The unit cube [0,1]^3 with n x n squares per face, each split into two triangles along the
/// diagonal from its lowest to its highest corner (the diagonals of the Kuhn triangulation of the
/// grid, so the grid's 6 n^3 Kuhn tets fit it exactly). Outward; face labels 1..6 for
/// x=0, x=1, y=0, y=1, z=0, z=1. Vertex coordinates are i / n, computed as double(i) / n.
TriangleSoup make_box(int n);

/// The unit sphere from an icosahedron subdivided `level` times (20 * 4^level triangles),
/// outward, label 1.
TriangleSoup make_icosphere(int level);

}  // namespace tetfront
