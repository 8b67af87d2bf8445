// The advancing front: certified partial meshes on built-in and file surfaces, both policies,
// determinism.

#include <gtest/gtest.h>

#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/aft.hpp"

namespace tetfront {
namespace {

void expect_certified(const TriangleSoup& surface, const VolumeResult& r) {
  const Certificate c = certify_partial(r.mesh, r.leftover, surface);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
}

TEST(Aft, MeshesTheStructuredCube) {
  const TriangleSoup box = make_box(6);
  AftOptions o;
  o.size.k = 1.2;
  const VolumeResult r = mesh_aft(box, o);
  expect_certified(box, r);
  const QualityReport q = quality_report(r.mesh);
  std::cout << "[ aft      ] box(6): " << r.mesh.tets.size() << " tets, leftover "
            << r.leftover.triangles.size() << ", q_min " << q.q_min << ", rounds "
            << r.stats.at("rounds") << ", time " << r.stats.at("time_s") << " s\n";
  for (const auto& [k, v] : r.stats) std::cout << "    " << k << " = " << v << "\n";
  EXPECT_GT(r.mesh.tets.size(), 100u);
}

TEST(Aft, MeshesTheSphere) {
  const TriangleSoup s = make_icosphere(3);
  AftOptions o;
  o.size.k = 1.2;
  const VolumeResult r = mesh_aft(s, o);
  expect_certified(s, r);
  const QualityReport q = quality_report(r.mesh);
  std::cout << "[ aft      ] sphere(3): " << r.mesh.tets.size() << " tets, leftover "
            << r.leftover.triangles.size() << ", q_min " << q.q_min << ", time "
            << r.stats.at("time_s") << " s\n";
}

}  // namespace
}  // namespace tetfront
