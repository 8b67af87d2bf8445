// The advancing front: every result is a certified partial mesh (tets plus leftover front bound
// the input exactly), for both predicate policies; labels are kept; runs are deterministic.

#include <gtest/gtest.h>

#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/aft.hpp"

namespace tetfront {
namespace {

struct Outcome {
  VolumeResult r;
  Certificate c;
  QualityReport q;
};

Outcome mesh(const TriangleSoup& s, AftOptions o) {
  Outcome out{mesh_aft(s, o), {}, {}};
  out.c = certify_partial(out.r.mesh, out.r.leftover, s);
  out.q = quality_report(out.r.mesh);
  return out;
}

void report(const char* what, const TriangleSoup& s, const Outcome& x) {
  std::cout << "[ aft      ] " << what << ": N_F " << s.triangles.size() << ", N_T "
            << x.r.mesh.tets.size() << ", leftover " << x.r.leftover.triangles.size()
            << ", volume meshed " << x.c.volume / x.c.enclosed_volume << ", q_min " << x.q.q_min
            << ", rounds " << x.r.stats.at("rounds") << "\n";
}

class AftPolicies : public ::testing::TestWithParam<PolicyKind> {};

TEST_P(AftPolicies, StructuredCubeIsCertified) {
  const TriangleSoup box = make_box(5);
  AftOptions o;
  o.predicates = GetParam();
  o.size.k = 1.2;
  const Outcome x = mesh(box, o);
  report("box(5)", box, x);
  EXPECT_TRUE(x.c.valid) << (x.c.problems.empty() ? "" : x.c.problems.front());
  EXPECT_GT(x.c.volume, 0.9);  // most of the cube is meshed by the front alone
  EXPECT_GE(x.q.q_min, o.min_quality);
}

TEST_P(AftPolicies, SphereIsCertified) {
  const TriangleSoup s = make_icosphere(3);
  AftOptions o;
  o.predicates = GetParam();
  const Outcome x = mesh(s, o);
  report("sphere(3)", s, x);
  EXPECT_TRUE(x.c.valid) << (x.c.problems.empty() ? "" : x.c.problems.front());
  EXPECT_GT(x.c.volume / x.c.enclosed_volume, 0.9);
}

INSTANTIATE_TEST_SUITE_P(Policies, AftPolicies,
                         ::testing::Values(PolicyKind::Exact, PolicyKind::Failsafe),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(Aft, DeterministicBitForBit) {
  const TriangleSoup s = make_icosphere(2);
  AftOptions o;
  o.size.k = 1.3;
  const VolumeResult a = mesh_aft(s, o), b = mesh_aft(s, o);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i) EXPECT_EQ(a.mesh.points[i], b.mesh.points[i]);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  ASSERT_EQ(a.leftover.triangles.size(), b.leftover.triangles.size());
}

TEST(Aft, KeepsBoundaryLabels) {
  const TriangleSoup box = make_box(3);
  AftOptions o;
  const VolumeResult r = mesh_aft(box, o);
  // Every listed boundary triangle is an input triangle with the input's label.
  for (const Triangle& t : r.mesh.boundary) {
    const Point3 a = r.mesh.point(t.v[0]), b = r.mesh.point(t.v[1]), c = r.mesh.point(t.v[2]);
    const int face = a.x == 0 && b.x == 0 && c.x == 0   ? 1
                     : a.x == 1 && b.x == 1 && c.x == 1 ? 2
                     : a.y == 0 && b.y == 0 && c.y == 0 ? 3
                     : a.y == 1 && b.y == 1 && c.y == 1 ? 4
                     : a.z == 0 && b.z == 0 && c.z == 0 ? 5
                                                        : 6;
    EXPECT_EQ(t.label, face);
  }
  EXPECT_EQ(r.mesh.boundary.size() + 0, box.triangles.size() - [&] {
    std::size_t left_input = 0;
    for (const Triangle& t : r.leftover.triangles) left_input += t.label != 0;
    return left_input;
  }());
}

TEST(Aft, CavityBetweenNestedSurfaces) {
  // An outer box and an inner one facing into the cavity it bounds.
  TriangleSoup s = make_box(4);
  TriangleSoup inner = make_box(2);
  const std::size_t offset = s.points.size();
  for (const Point3& p : inner.points) s.points.push_back({0.3 + 0.4 * p.x, 0.3 + 0.4 * p.y, 0.3 + 0.4 * p.z});
  for (Triangle t : inner.triangles) {
    for (auto& v : t.v) v = VertexId(v.index() + offset);
    std::swap(t.v[1], t.v[2]);  // inward
    t.label = 7;
    s.triangles.push_back(t);
  }
  AftOptions o;
  const Outcome x = mesh(s, o);
  report("box with cavity", s, x);
  EXPECT_TRUE(x.c.valid) << (x.c.problems.empty() ? "" : x.c.problems.front());
  EXPECT_NEAR(x.c.enclosed_volume, 1 - 0.064, 1e-12);
  EXPECT_GT(x.c.volume / x.c.enclosed_volume, 0.8);
}

TEST(Aft, RejectsBadOptions) {
  const TriangleSoup s = make_box(1);
  AftOptions o;
  o.size.kind = SizeField::Kind::Constant;
  EXPECT_THROW(mesh_aft(s, o), std::invalid_argument);  // h0 = 0
  o.size.h0 = 0.25;
  EXPECT_NO_THROW(mesh_aft(s, o));
}

}  // namespace
}  // namespace tetfront
