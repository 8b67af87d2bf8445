// Tetrahedron measures: volume, the paper's quality q_T, dihedral angles, radius ratio.
// Floating point: these measure, they do not decide (decisions use the predicates).
#pragma once

#include <array>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// Signed volume det[b-a, c-a, d-a] / 6: positive for a positively oriented tetrahedron.
double signed_volume(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// The paper's quality q_T = 36 sqrt(2) V / sum_{i<j} l_ij^3, with V the signed volume:
/// 1 for the regular tetrahedron, 0 for a flat one, negative for an inverted one.
double quality(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// The cube of |q - p|, as quality() measures an edge (the same in either direction).
double edge_cube(const Point3& p, const Point3& q);

/// quality(a, b, c, d) from its six edge cubes (edge_cube of ab, ac, ad, bc, bd, cd, in that
/// order), summed as quality() sums them: the value is quality()'s to the last bit. For
/// callers that rate many tets over a few points, such as the triangulations of an edge's ring.
double quality_from_cubes(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                          const std::array<double, 6>& cubes);

/// quality(a, b, c, x) for one face abc and many points x, with the face's three edges
/// measured once: the same operations in the same order, so the value is quality()'s to the
/// last bit (a search can compare it with the q_T of existing tets).
class FaceQuality {
 public:
  FaceQuality(const Point3& a, const Point3& b, const Point3& c);
  double at(const Point3& x) const;

 private:
  Point3 a_, b_, c_;
  double ab3_, ac3_, bc3_;  ///< the cubes of the face's edge lengths
};

/// q_T with its sign decided exactly (orient3d): the magnitude is quality()'s, the sign is
/// the true orientation's, and a flat tetrahedron gives exactly 0. For reports of a mesh, where
/// a valid flat sliver must not show as inverted because its volume rounded below zero.
double quality_exact_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// The six interior dihedral angles in radians, at the edges ab, ac, ad, bc, bd, cd.
/// A degenerate tetrahedron gives angles of 0 or pi at its flat edges.
std::array<double, 6> dihedral_angles(const Point3& a, const Point3& b, const Point3& c,
                                      const Point3& d);

/// 3 r_in / r_circ: 1 for the regular tetrahedron, 0 for a degenerate one; negative when
/// inverted (the sign of the volume).
double radius_ratio(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

}  // namespace tetfront
