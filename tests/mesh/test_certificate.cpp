// The certificate accepts valid meshes and rejects each kind of broken one.

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "support/meshes.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"

namespace tetfront {
namespace {

TEST(Certificate, KuhnCubeIsValid) {
  for (int n : {1, 2, 5}) {
    const TetMesh m = test::kuhn_cube(n);
    const TriangleSoup box = make_box(n);
    const Certificate c = certify(m, box);
    EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
    EXPECT_NEAR(c.volume, 1.0, 1e-14);
    EXPECT_NEAR(c.enclosed_volume, 1.0, 1e-14);
    EXPECT_EQ(m.tets.size(), std::size_t(6 * n * n * n));
  }
}

TEST(Certificate, BoundaryOfTheKuhnCubeIsTheBox) {
  const TetMesh m = test::kuhn_cube(3);
  const TriangleSoup b = boundary_of(m);
  EXPECT_EQ(b.triangles.size(), make_box(3).triangles.size());
  EXPECT_NEAR(enclosed_volume(b), 1.0, 1e-14);
}

TEST(Certificate, RejectsAnInvertedTet) {
  TetMesh m = test::kuhn_cube(2);
  std::swap(m.tets[7][0], m.tets[7][1]);
  const Certificate c = certify(m, make_box(2));
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.inverted, 1u);
  EXPECT_GT(c.same_side_faces + c.extra_boundary, 0u);
}

TEST(Certificate, RejectsAMissingTet) {
  TetMesh m = test::kuhn_cube(2);
  m.tets.erase(m.tets.begin() + 20);
  m.region.pop_back();
  const Certificate c = certify(m, make_box(2));
  EXPECT_FALSE(c.valid);
  EXPECT_GT(c.extra_boundary + c.missing_boundary, 0u);
  EXPECT_GT(c.volume_error, 1e-3);
}

// A surface that shares nothing with the mesh: every boundary face of the tets is extra and
// every surface triangle missing. The faces then outnumber the certificate's estimate of them
// ((4 N_T + N_S) / 2), so its face table grows while it counts: no face may be lost or doubled.
TEST(Certificate, CountsEveryFaceOfAnUnrelatedSurface) {
  for (int n : {1, 2, 4}) {
    const TetMesh m = test::kuhn_cube(n);
    TriangleSoup far = make_box(n);
    for (Point3& p : far.points) p.x += 10;
    const Certificate c = certify(m, far);
    EXPECT_FALSE(c.valid);
    EXPECT_EQ(c.extra_boundary, far.triangles.size()) << n;
    EXPECT_EQ(c.missing_boundary, far.triangles.size()) << n;
    EXPECT_EQ(c.unmatched_vertices, far.points.size()) << n;
  }
}

TEST(Certificate, RejectsAMovedBoundaryVertex) {
  TetMesh m = test::kuhn_cube(2);
  // Vertex (0, 0.5, 0.5) lies on the face x = 0; move it by one ulp along x: still a valid
  // tetrahedralization of a slightly different solid, but not of the given surface.
  for (Point3& p : m.points)
    if (p == Point3{0, 0.5, 0.5}) p.x = std::nextafter(0.0, 1.0);
  const Certificate c = certify(m, make_box(2));
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.unmatched_vertices, 1u);
}

TEST(Certificate, RejectsAnOverlappingTet) {
  TetMesh m = test::kuhn_cube(2);
  m.tets.push_back(m.tets[3]);  // the same tet twice
  m.region.push_back(1);
  const Certificate c = certify(m, make_box(2));
  EXPECT_FALSE(c.valid);
  EXPECT_GT(c.same_side_faces, 0u);
}

TEST(Certificate, PartialMeshWithItsFront) {
  const TetMesh full = test::kuhn_cube(3);
  TetMesh done;
  done.points = full.points;
  TetMesh rest = done;
  for (std::size_t t = 0; t < full.tets.size(); ++t) {
    const Point3& p = full.point(full.tets[t][0]);
    (p.x + p.y + p.z < 1.5 ? done : rest).tets.push_back(full.tets[t]);
  }
  const Front front = boundary_of(rest);  // outward of the unmeshed part
  const TriangleSoup box = make_box(3);
  const Certificate c = certify_partial(done, front, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_NEAR(c.volume + c.front_volume, 1.0, 1e-14);
  EXPECT_GT(c.front_volume, 0.1);

  // Without the front it is not a mesh of the box; with a front that lost a face it is not closed.
  EXPECT_FALSE(certify(done, box).valid);
  Front broken = front;
  broken.triangles.pop_back();
  const Certificate d = certify_partial(done, broken, box);
  EXPECT_FALSE(d.valid);
  EXPECT_GT(d.open_front_edges, 0u);
  // The empty mesh with the whole surface as its front is a valid start.
  TetMesh none;
  EXPECT_TRUE(certify_partial(none, box, box).valid);
}

TEST(Certificate, ListedBoundaryLabels) {
  TetMesh m = test::kuhn_cube(1);
  const TriangleSoup box = make_box(1);
  m.boundary = box.triangles;  // same vertex ids? map by coordinates below
  for (auto& t : m.boundary)
    for (auto& v : t.v) {
      const Point3 p = box.point(v);
      v = VertexId(int(std::lround(p.x) * 4 + std::lround(p.y) * 2 + std::lround(p.z)));
    }
  EXPECT_TRUE(certify(m, box).valid);
  m.boundary[0].label = 99;
  const Certificate c = certify(m, box);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.label_mismatches, 1u);
}

/// The star of the boundary triangles from an inside point: a valid mesh of a convex surface.
TetMesh cone(const TriangleSoup& boundary, const Point3& apex) {
  TetMesh m;
  m.points = boundary.points;
  m.points.push_back(apex);
  const VertexId p(static_cast<std::uint32_t>(m.points.size() - 1));
  for (const Triangle& t : boundary.triangles) {
    m.tets.push_back({t.v[0], t.v[2], t.v[1], p});
    m.region.push_back(0);
  }
  return m;
}

/// The box's triangles on z = 0.
std::vector<std::size_t> bottom(const TriangleSoup& box) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < box.triangles.size(); ++i) {
    bool on = true;
    for (VertexId v : box.triangles[i].v) on = on && box.point(v).z == 0;
    if (on) out.push_back(i);
  }
  return out;
}

TEST(RefinementCertificate, AcceptsASurfaceSplitAtAPointOnIt) {
  const TriangleSoup box = make_box(1);
  const std::size_t f = bottom(box).at(0);
  const Triangle t = box.triangles[f];
  // The centroid of a triangle on z = 0 lies exactly on it; the triangle becomes three.
  auto refined = [&](double dz) {
    TriangleSoup r = box;
    const Point3 &a = box.point(t.v[0]), &b = box.point(t.v[1]), &c = box.point(t.v[2]);
    r.points.push_back({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, dz});
    const VertexId s(static_cast<std::uint32_t>(r.points.size() - 1));
    r.triangles[f] = {{t.v[0], t.v[1], s}, t.label};
    r.triangles.push_back({{t.v[1], t.v[2], s}, t.label});
    r.triangles.push_back({{t.v[2], t.v[0], s}, t.label});
    return r;
  };
  const TetMesh m = cone(refined(0), {0.5, 0.5, 0.5});
  const Certificate c = certify_refinement(m, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.split_triangles, 1u);
  EXPECT_EQ(c.off_surface, 0u);
  EXPECT_EQ(c.uncovered, 0u);
  EXPECT_FALSE(certify(m, box).valid);  // not the surface itself
  // The point 1e-6 below the face: a valid mesh, but its boundary is off the surface.
  const Certificate off = certify_refinement(cone(refined(-1e-6), {0.5, 0.5, 0.5}), box);
  EXPECT_FALSE(off.valid);
  EXPECT_EQ(off.off_surface, 3u);
  EXPECT_EQ(off.uncovered, 1u);
}

// Needles (1e-3 to 1e-6 wide and 2 long, as in the caps of prisms over random angles): the
// distance from a point to the triangle is found well-conditioned, from the plane and the edges.
// (The closest-point region tests of the textbook form difference products of the edge vectors,
// which lose the width of a needle: a point on it was found 1e-7 away, and the refinement was
// rejected.) A point 1e-8 off the needle's plane is still found off the surface.
TEST(RefinementCertificate, AcceptsSplitNeedles) {
  for (double width : {1e-3, 1e-4, 1e-5, 1e-6}) {
    // Bottom cap (0, 2, 1): the needle, its short edge from vertex 1 to 2, its long edges
    // from vertex 0 across the circle (not along an axis: points on them are rounded).
    const TriangleSoup prism = test::prism_over_angles({0.3, 2.0, 2.0 + width, 4.8}, 0.3, 1.0);
    Point3 inside{0, 0, 0.15};
    for (int k = 0; k < 4; ++k) inside = {inside.x + prism.points[k].x / 4, inside.y + prism.points[k].y / 4, 0.15};
    // The refined surface r, meshed as a cone: a refinement of the prism splitting `split` of
    // its triangles, or (off) not one.
    auto expect_refinement = [&](const TriangleSoup& r, unsigned split, bool off, const std::string& what) {
      const TetMesh m = cone(r, inside);
      const Certificate own = certify(m, r);
      ASSERT_TRUE(own.valid) << what << ": " << (own.problems.empty() ? "" : own.problems.front());
      const Certificate cert = certify_refinement(m, prism);
      if (off) {
        EXPECT_FALSE(cert.valid) << what;
        EXPECT_GT(cert.off_surface, 0u) << what;
        return;
      }
      EXPECT_TRUE(cert.valid) << what << ": " << (cert.problems.empty() ? "" : cert.problems.front());
      EXPECT_EQ(cert.split_triangles, split) << what;
    };
    std::size_t needle = prism.triangles.size();
    for (std::size_t i = 0; i < prism.triangles.size(); ++i) {
      const Triangle& t = prism.triangles[i];
      if (t.v[0].value == 2 && t.v[1].value == 1 && t.v[2].value == 0) needle = i;
      if (t.v[0].value == 0 && t.v[1].value == 2 && t.v[2].value == 1) needle = i;
    }
    ASSERT_LT(needle, prism.triangles.size());
    const Triangle t = prism.triangles[needle];
    for (double u : {1.0 / 3, 0.01, 0.99})
      for (double z : {0.0, -1e-8}) {
        // A point inside the needle (rounded), the needle cut into three at it; off the plane
        // (by 30 times the certificate's tolerance) only at the centroid, where the cone's tets
        // on it stay positive.
        if (z != 0 && u != 1.0 / 3) continue;
        TriangleSoup r = prism;
        const Point3 &a = prism.point(t.v[0]), &b = prism.point(t.v[1]), &c = prism.point(t.v[2]);
        const double w = (1 - u) / 2;
        r.points.push_back({u * a.x + w * (b.x + c.x), u * a.y + w * (b.y + c.y), z});
        const VertexId s(static_cast<std::uint32_t>(r.points.size() - 1));
        r.triangles[needle] = {{t.v[0], t.v[1], s}, t.label};
        r.triangles.push_back({{t.v[1], t.v[2], s}, t.label});
        r.triangles.push_back({{t.v[2], t.v[0], s}, t.label});
        expect_refinement(r, 1, z != 0,
                          "width " + std::to_string(width) + " u " + std::to_string(u) + " z " + std::to_string(z));
      }
    // Points on the needle's long edge from vertex 0 to 2 (rounded), both triangles on it split.
    for (double u : {0.5, 0.3, 0.999}) {
      TriangleSoup r = prism;
      const Point3 &a = prism.point(VertexId(0)), &b = prism.point(VertexId(2));
      r.points.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), 0.0});
      const VertexId s(static_cast<std::uint32_t>(r.points.size() - 1));
      int split = 0;
      for (std::size_t i = 0, n = r.triangles.size(); i < n; ++i) {
        const Triangle f = r.triangles[i];
        for (int k = 0; k < 3; ++k) {
          const VertexId x = f.v[k], y = f.v[(k + 1) % 3], z = f.v[(k + 2) % 3];
          if (!((x.value == 0 && y.value == 2) || (x.value == 2 && y.value == 0))) continue;
          r.triangles[i] = {{x, s, z}, f.label};
          r.triangles.push_back({{s, y, z}, f.label});
          ++split;
        }
      }
      ASSERT_EQ(split, 2);
      expect_refinement(r, 2, false, "width " + std::to_string(width) + " edge u " + std::to_string(u));
    }
  }
}

TEST(RefinementCertificate, RejectsFacesAcrossAnInputEdge) {
  // The bottom square cut along its other diagonal: the same points and the same plane, but
  // each new triangle lies across the input's diagonal, on neither input triangle.
  const TriangleSoup box = make_box(1);
  const std::vector<std::size_t> f = bottom(box);
  ASSERT_EQ(f.size(), 2u);
  TriangleSoup r = box;
  // The square's corners in order around it, from the two triangles.
  const Triangle a = box.triangles[f[0]], b = box.triangles[f[1]];
  VertexId apex_b = b.v[0];
  for (VertexId v : b.v)
    if (v != a.v[0] && v != a.v[1] && v != a.v[2]) apex_b = v;
  // a = (p, q, s) and b shares the edge it does not: find the corner of a off that edge.
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    const VertexId x = a.v[(i + 1) % 3], y = a.v[(i + 2) % 3];
    bool shared = false;
    for (int j = 0; j < 3; ++j)
      shared = shared || (b.v[j] == y && b.v[(j + 1) % 3] == x);
    if (shared) k = i;
  }
  const VertexId p = a.v[k], q = a.v[(k + 1) % 3], s = a.v[(k + 2) % 3];  // q s is the diagonal
  r.triangles[f[0]] = {{p, q, apex_b}, a.label};
  r.triangles[f[1]] = {{p, apex_b, s}, b.label};
  const TetMesh m = cone(r, {0.5, 0.5, 0.5});
  ASSERT_TRUE(certify(m, r).valid);
  const Certificate c = certify_refinement(m, box);
  EXPECT_FALSE(c.valid);
  EXPECT_EQ(c.off_surface, 2u);
  EXPECT_EQ(c.uncovered, 2u);
}

TEST(QualityReport, KuhnTetrahedra) {
  const QualityReport r = quality_report(test::kuhn_cube(2));
  // Kuhn tet edges 1, 1, 1, sqrt2, sqrt2, sqrt3 (scaled): q = 6 sqrt2 / (3 + 4 sqrt2 + 3 sqrt3).
  const double q = 6 * std::sqrt(2.0) / (3 + 4 * std::sqrt(2.0) + 3 * std::sqrt(3.0));
  EXPECT_EQ(r.n_tets, 48u);
  EXPECT_EQ(r.n_vertices, 27u);
  EXPECT_NEAR(r.q_min, q, 1e-14);
  EXPECT_NEAR(r.q_mean, q, 1e-14);
  EXPECT_EQ(r.above[0], 48u);
  EXPECT_NEAR(r.min_dihedral_deg, 45, 1e-9);
  EXPECT_NEAR(r.max_dihedral_deg, 90, 1e-9);
}

TEST(BuiltinSurfaces, BoxAndSphereAreClosedAndOutward) {
  const TriangleSoup box = make_box(4);
  EXPECT_EQ(box.triangles.size(), 12u * 16u);
  EXPECT_EQ(box.points.size(), 6u * 16u + 2);  // V = F/2 + 2
  EXPECT_NEAR(enclosed_volume(box), 1.0, 1e-14);
  const TriangleSoup s = make_icosphere(3);
  EXPECT_EQ(s.triangles.size(), 20u * 64u);
  EXPECT_EQ(s.points.size(), 10u * 64u + 2);
  const double v = enclosed_volume(s);
  EXPECT_GT(v, 4.0);  // below 4 pi / 3 = 4.19, the inscribed polyhedron
  EXPECT_LT(v, 4 * std::numbers::pi / 3);
  EXPECT_THROW(make_box(0), std::invalid_argument);
}

}  // namespace
}  // namespace tetfront
