#include "tetfront/mesh/certificate.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/mesh/face_map.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

constexpr std::size_t kMaxProblemsPerKind = 10;
constexpr double kVolumeTolerance = 1e-12;

/// Neumaier's compensated sum.
struct Sum {
  double s = 0, c = 0;
  void add(double x) {
    const double t = s + x;
    c += std::fabs(s) >= std::fabs(x) ? (s - t) + x : (x - t) + s;
    s = t;
  }
  double value() const { return s + c; }
};

struct PointBits {
  std::uint64_t x, y, z;
  friend bool operator==(const PointBits&, const PointBits&) = default;
};
struct PointBitsHash {
  std::size_t operator()(const PointBits& p) const noexcept {
    std::uint64_t h = p.x * 0x9E3779B97F4A7C15ull;
    h ^= p.y + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= p.z + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
PointBits bits(const Point3& p) {
  // +0.0 and -0.0 are the same point.
  auto b = [](double v) { return std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v); };
  return {b(p.x), b(p.y), b(p.z)};
}

/// One index space for the vertices of several meshes, by exact coordinates.
class VertexIndex {
 public:
  std::uint32_t id(const Point3& p) {
    const auto [it, inserted] = ids_.try_emplace(bits(p), static_cast<std::uint32_t>(ids_.size()));
    return it->second;
  }
  bool contains(const Point3& p) const { return ids_.count(bits(p)) > 0; }
  std::size_t size() const { return ids_.size(); }

 private:
  std::unordered_map<PointBits, std::uint32_t, PointBitsHash> ids_;
};


struct Reporter {
  Certificate& c;
  std::unordered_map<std::string, std::size_t> per_kind;
  void operator()(const std::string& kind, const std::string& message) {
    c.valid = false;
    if (per_kind[kind]++ < kMaxProblemsPerKind) c.problems.push_back(message);
  }
};

std::string ids(const std::array<VertexId, 4>& t) {
  std::ostringstream os;
  os << t[0] << " " << t[1] << " " << t[2] << " " << t[3];
  return os.str();
}

/// Checks that a chain of oriented faces is closed: every edge is used as often in each direction.
std::size_t open_edges(const std::vector<std::array<std::uint32_t, 3>>& faces) {
  std::unordered_map<std::uint64_t, long> balance;
  for (const auto& f : faces)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = f[i], b = f[(i + 1) % 3];
      balance[edge_key(a, b)] += a < b ? 1 : -1;
    }
  return static_cast<std::size_t>(
      std::count_if(balance.begin(), balance.end(), [](const auto& e) { return e.second != 0; }));
}

}  // namespace

namespace {

/// The bounding box of `seed` and the points the triangles use.
std::pair<Point3, Point3> triangles_box(const TriangleSoup& s, const Point3& seed) {
  Point3 lo = seed, hi = lo;
  for (const Triangle& t : s.triangles)
    for (VertexId v : t.v) {
      const Point3& p = s.point(v);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  return {lo, hi};
}

}  // namespace

double enclosed_volume(const TriangleSoup& s) {
  if (s.triangles.empty()) return 0;
  // Against the centre of the bounding box, where the cone volumes are smallest.
  const auto [lo, hi] = triangles_box(s, s.points.empty() ? Point3{} : s.points[0]);
  const Point3 r{lo.x / 2 + hi.x / 2, lo.y / 2 + hi.y / 2, lo.z / 2 + hi.z / 2};
  Sum sum;
  for (const Triangle& t : s.triangles)
    sum.add(signed_volume(r, s.point(t.v[0]), s.point(t.v[1]), s.point(t.v[2])));
  return sum.value();
}

TriangleSoup boundary_of(const TetMesh& m) {
  // Labels come from the mesh's listed boundary triangles, where it has them.
  FaceMap<int> labels(m.boundary.size(), 80);
  for (const Triangle& t : m.boundary) labels[face_key({t.v[0].value, t.v[1].value, t.v[2].value})] = t.label;
  // Each face with the first tet's orientation of it and the number of tets on it.
  FaceMap<std::pair<Triangle, int>> faces(2 * m.tets.size() + 1, 80);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const auto f = m.face({TetId(t), i});
      auto& entry = faces[face_key({f[0].value, f[1].value, f[2].value})];
      if (entry.second++ == 0) entry.first = Triangle{f, 0};
    }
  TriangleSoup out;
  out.points = m.points;
  faces.for_each([&](const FaceKey& k, const std::pair<Triangle, int>& entry) {
    if (entry.second != 1) return;
    Triangle t = entry.first;
    if (const int* l = labels.find(k)) t.label = *l;
    out.triangles.push_back(t);
  });
  std::sort(out.triangles.begin(), out.triangles.end(), [](const Triangle& a, const Triangle& b) {
    return a.v < b.v;
  });
  return out;
}

Certificate certify(const TetMesh& tets, const TriangleSoup& surface) {
  return certify_partial(tets, Front{}, surface);
}

Certificate certify_partial(const TetMesh& m, const Front& front, const TriangleSoup& surface) {
  Certificate c;
  Reporter report{c, {}};

  // Vertices: the mesh's points first, so that their ids are the mesh's own.
  VertexIndex index;
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (index.id(m.points[v]) != v)
      report("duplicate", "mesh vertices " + std::to_string(index.id(m.points[v])) + " and " +
                              std::to_string(v) + " have the same coordinates");
  for (const Point3& p : front.points) index.id(p);  // a partial mesh's vertices include the front's
  for (std::size_t v = 0; v < surface.points.size(); ++v)
    if (!index.contains(surface.points[v])) {
      ++c.unmatched_vertices;
      report("vertex", "surface vertex " + std::to_string(v) + " is not a mesh vertex");
    }

  // Orientation, exactly.
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    const Sign s = orient3d(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3]));
    if (s != Sign::Positive) {
      ++c.inverted;
      report("inverted", "tet " + std::to_string(t) + " (vertices " + ids(v) + ") is " +
                             (s == Sign::Zero ? "flat" : "inverted"));
    }
  }

  // Faces: each key collects the orientations of the tets on it.
  struct FaceUse {
    int tets = 0, tet_orientation = 0, chain = 0, surface = 0, surface_label = 0;
    std::uint32_t first_tet = 0;
  };
  // A face is on two tets or on one tet and the surface or front: (4 N_T + N_S + N_F) / 2 faces.
  FaceMap<FaceUse> faces(2 * m.tets.size() + (front.triangles.size() + surface.triangles.size()) / 2 + 1, 80);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const auto f = m.face({TetId(t), i});
      int o;
      FaceUse& u = faces[face_key({f[0].value, f[1].value, f[2].value}, o)];
      if (u.tets == 1 && u.tet_orientation == o) {
        ++c.same_side_faces;
        report("same-side", "tets " + std::to_string(u.first_tet) + " and " + std::to_string(t) +
                                " lie on the same side of their common face");
      }
      if (u.tets == 2) {
        ++c.overshared_faces;
        report("overshared", "a face of tet " + std::to_string(t) + " belongs to three tets");
      }
      if (u.tets == 0) u.first_tet = static_cast<std::uint32_t>(t);
      ++u.tets;
      u.tet_orientation += o;
      u.chain += o;
    }
  // Interior faces cancel in the chain; front faces add (their orientation is outward of the
  // unmeshed region, so a face between tets and front cancels too).
  std::vector<std::array<std::uint32_t, 3>> front_faces;
  for (const Triangle& t : front.triangles) {
    const std::array<std::uint32_t, 3> f{index.id(front.point(t.v[0])),
                                         index.id(front.point(t.v[1])),
                                         index.id(front.point(t.v[2]))};
    front_faces.push_back(f);
    int o;
    faces[face_key(f, o)].chain += o;
  }
  for (std::size_t i = 0; i < surface.triangles.size(); ++i) {
    const Triangle& t = surface.triangles[i];
    int o;
    FaceUse& u = faces[face_key({index.id(surface.point(t.v[0])), index.id(surface.point(t.v[1])),
                               index.id(surface.point(t.v[2]))},
                              o)];
    u.surface += o;
    u.surface_label = t.label;
  }
  faces.for_each([&](const FaceKey& k, const FaceUse& u) {
    if (u.chain == u.surface) return;
    std::ostringstream where;
    where << "face (" << k.v[0] << " " << k.v[1] << " " << k.v[2] << ")";
    if (u.surface != 0 && u.chain == 0) {
      ++c.missing_boundary;
      report("missing", "surface triangle " + where.str() + " is not covered");
    } else {
      ++c.extra_boundary;
      report("extra", where.str() + (u.surface != 0 ? " covers a surface triangle inside out"
                                                    : " is a boundary face that is not in the surface"));
    }
  });
  if (!front.triangles.empty()) {
    c.open_front_edges = open_edges(front_faces);
    if (c.open_front_edges)
      report("front", "the front is not closed: " + std::to_string(c.open_front_edges) +
                          " edges are not used equally often in both directions");
  }
  // Listed boundary triangles: real boundary faces, outward, with the surface's labels.
  for (std::size_t i = 0; i < m.boundary.size(); ++i) {
    const auto& f = m.boundary[i].v;
    int o;
    const FaceUse* u = faces.find(face_key({f[0].value, f[1].value, f[2].value}, o));
    if (u == nullptr || u->tets != 1 || u->tet_orientation != o) {
      ++c.label_mismatches;
      report("listed", "listed boundary triangle " + std::to_string(i) +
                           " is not an outward boundary face of the tets");
    } else if (u->surface != 0 && u->surface_label != m.boundary[i].label) {
      ++c.label_mismatches;
      report("label", "boundary triangle " + std::to_string(i) + " has label " +
                          std::to_string(m.boundary[i].label) + ", the surface says " +
                          std::to_string(u->surface_label));
    }
  }

  Sum volume;
  for (const auto& v : m.tets)
    volume.add(signed_volume(m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])));
  c.volume = volume.value();
  c.front_volume = enclosed_volume(front);
  c.enclosed_volume = enclosed_volume(surface);
  if (!(c.enclosed_volume > 0)) {
    report("volume", "the surface encloses no positive volume");
  } else {
    c.volume_error = std::fabs(c.volume + c.front_volume - c.enclosed_volume) / c.enclosed_volume;
    if (!(c.volume_error <= kVolumeTolerance)) {
      std::ostringstream os;
      os << "tet volumes " << c.volume << (front.triangles.empty() ? "" : " plus front volume ")
         << (front.triangles.empty() ? "" : std::to_string(c.front_volume)) << " differ from the enclosed volume "
         << c.enclosed_volume << " by " << c.volume_error << " relative";
      report("volume", os.str());
    }
  }
  return c;
}

namespace {

Point3 minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot3(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross3(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double area(const Point3& a, const Point3& b, const Point3& c) {
  return 0.5 * std::sqrt(dot3(cross3(minus(b, a), minus(c, a)), cross3(minus(b, a), minus(c, a))));
}

/// |p - x|^2 for the point x of segment xy nearest p.
double dist2_to_segment(const Point3& p, const Point3& x, const Point3& y) {
  const Point3 d = minus(y, x);
  const double dd = dot3(d, d);
  const double t = dd > 0 ? std::clamp(dot3(minus(p, x), d) / dd, 0.0, 1.0) : 0.0;
  const Point3 q{x.x + t * d.x, x.y + t * d.y, x.z + t * d.z};
  return dot3(minus(p, q), minus(p, q));
}

/// The squared distance from p to triangle abc, well-conditioned on needles and caps: the
/// distance to the plane where p projects inside, to the nearest edge otherwise. The normal is
/// the cross product of the two shorter edges (at the largest angle), so that a needle's long
/// edges, nearly parallel, do not lose its width; a point that projects next to an edge, inside
/// or out up to rounding, is measured to the edge. (The textbook closest-point region tests
/// difference products of the edge vectors and lost a needle's width: a point on one, 3e-5 wide,
/// was found 9e-8 away from it.)
double dist2_to_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  const Point3* v[3] = {&a, &b, &c};
  // The vertex opposite the longest edge.
  int k = 0;
  double longest = -1;
  for (int i = 0; i < 3; ++i) {
    const Point3 e = minus(*v[(i + 2) % 3], *v[(i + 1) % 3]);
    const double l2 = dot3(e, e);
    if (l2 > longest) longest = l2, k = i;
  }
  const Point3 &x = *v[k], &y = *v[(k + 1) % 3], &z = *v[(k + 2) % 3];
  const Point3 n = cross3(minus(y, x), minus(z, x));
  const double nn = dot3(n, n);
  auto inner = [&](const Point3& s, const Point3& t) { return dot3(cross3(minus(t, s), minus(p, s)), n) >= 0; };
  if (nn > 0 && inner(x, y) && inner(y, z) && inner(z, x)) {
    const double h = dot3(minus(p, x), n);
    return h * h / nn;
  }
  return std::min({dist2_to_segment(p, a, b), dist2_to_segment(p, b, c), dist2_to_segment(p, c, a)});
}

}  // namespace

Certificate certify_refinement(const TetMesh& m, const TriangleSoup& surface) {
  const TriangleSoup boundary = boundary_of(m);
  Certificate c = certify(m, boundary);
  Reporter report{c, {}};
  VertexIndex index;
  for (const Point3& p : m.points) index.id(p);
  for (std::size_t v = 0; v < surface.points.size(); ++v)
    if (!index.contains(surface.points[v])) {
      ++c.unmatched_vertices;
      report("vertex", "surface vertex " + std::to_string(v) + " is not a mesh vertex");
    }
  if (surface.triangles.empty()) return c;
  // A grid of about one cell per surface triangle; each triangle in the cells its box meets.
  const auto [lo, hi] = triangles_box(surface, surface.point(surface.triangles[0].v[0]));
  const double diag = std::sqrt(dot3(minus(hi, lo), minus(hi, lo)));
  const double tol = 1e-10 * diag;
  const int n = std::clamp(static_cast<int>(std::cbrt(double(surface.triangles.size()))), 1, 256);
  const Point3 span = minus(hi, lo);
  auto cell = [&](double x, double l, double s) {
    return s > 0 ? std::clamp(static_cast<int>((x - l) / s * n), 0, n - 1) : 0;
  };
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(n) * n * n);
  for (std::uint32_t i = 0; i < surface.triangles.size(); ++i) {
    const Triangle& t = surface.triangles[i];
    Point3 a = surface.point(t.v[0]), b = a;
    for (VertexId v : t.v) {
      const Point3& p = surface.point(v);
      a = {std::min(a.x, p.x), std::min(a.y, p.y), std::min(a.z, p.z)};
      b = {std::max(b.x, p.x), std::max(b.y, p.y), std::max(b.z, p.z)};
    }
    for (int x = cell(a.x - tol, lo.x, span.x); x <= cell(b.x + tol, lo.x, span.x); ++x)
      for (int y = cell(a.y - tol, lo.y, span.y); y <= cell(b.y + tol, lo.y, span.y); ++y)
        for (int z = cell(a.z - tol, lo.z, span.z); z <= cell(b.z + tol, lo.z, span.z); ++z)
          grid[(std::size_t(x) * n + y) * n + z].push_back(i);
  }
  std::vector<Sum> covered(surface.triangles.size());
  std::vector<std::size_t> pieces(surface.triangles.size(), 0);
  for (std::size_t f = 0; f < boundary.triangles.size(); ++f) {
    const Triangle& b = boundary.triangles[f];
    const Point3 &p = boundary.point(b.v[0]), &q = boundary.point(b.v[1]), &r = boundary.point(b.v[2]);
    const Point3 g{(p.x + q.x + r.x) / 3, (p.y + q.y + r.y) / 3, (p.z + q.z + r.z) / 3};
    const Point3 nb = cross3(minus(q, p), minus(r, p));
    // A face whose width is below the tolerance (three points on an input edge, up to
    // rounding, at a sliver against it) faces no particular way.
    const double longest = std::sqrt(std::max({dot3(minus(q, p), minus(q, p)), dot3(minus(r, q), minus(r, q)),
                                                dot3(minus(p, r), minus(p, r))}));
    const bool flat = !(std::sqrt(dot3(nb, nb)) > tol * longest);
    // The surface triangle holding all three vertices, the way the face faces (unless flat),
    // nearest the face's centroid.
    std::uint32_t best = 0xffffffffu;
    double best_d = INFINITY;
    for (std::uint32_t i : grid[(std::size_t(cell(g.x, lo.x, span.x)) * n + cell(g.y, lo.y, span.y)) * n +
                                cell(g.z, lo.z, span.z)]) {
      const Triangle& t = surface.triangles[i];
      const Point3 &a = surface.point(t.v[0]), &bb = surface.point(t.v[1]), &cc = surface.point(t.v[2]);
      if (!flat && !(dot3(nb, cross3(minus(bb, a), minus(cc, a))) > 0)) continue;
      bool on = true;
      for (const Point3* x : {&p, &q, &r}) on = on && dist2_to_triangle(*x, a, bb, cc) <= tol * tol;
      if (!on) continue;
      const double d = dist2_to_triangle(g, a, bb, cc);
      if (d < best_d) best_d = d, best = i;
    }
    if (best == 0xffffffffu) {
      ++c.off_surface;
      std::ostringstream os;
      os << "boundary face (" << b.v[0] << " " << b.v[1] << " " << b.v[2] << ") near (" << g.x << ", "
         << g.y << ", " << g.z << ") lies on no surface triangle";
      report("off-surface", os.str());
      continue;
    }
    covered[best].add(area(p, q, r));
    ++pieces[best];
  }
  for (std::size_t i = 0; i < surface.triangles.size(); ++i) {
    const Triangle& t = surface.triangles[i];
    const double a = area(surface.point(t.v[0]), surface.point(t.v[1]), surface.point(t.v[2]));
    c.split_triangles += pieces[i] > 1;
    if (!(std::fabs(covered[i].value() - a) <= 1e-9 * a)) {
      ++c.uncovered;
      std::ostringstream os;
      os << "surface triangle " << i << " (area " << a << ") is covered by boundary faces of area "
         << covered[i].value();
      report("uncovered", os.str());
    }
  }
  return c;
}

QualityReport quality_report(const TetMesh& m) {
  QualityReport r;
  r.n_vertices = m.points.size();
  r.n_tets = m.tets.size();
  if (m.tets.empty()) return r;
  r.q_min = INFINITY;
  r.min_dihedral_deg = INFINITY;
  r.max_dihedral_deg = -INFINITY;
  Sum q_sum;
  for (const auto& v : m.tets) {
    const Point3 &a = m.point(v[0]), &b = m.point(v[1]), &c = m.point(v[2]), &d = m.point(v[3]);
    const double q = quality_exact_sign(a, b, c, d);
    r.q_min = std::min(r.q_min, q);
    q_sum.add(q);
    double threshold = 0.1;
    for (auto& count : r.above) {
      count += q > threshold;
      threshold /= 10;
    }
    for (double angle : dihedral_angles(a, b, c, d)) {
      const double deg = angle * 180 / std::numbers::pi;
      r.min_dihedral_deg = std::min(r.min_dihedral_deg, deg);
      r.max_dihedral_deg = std::max(r.max_dihedral_deg, deg);
    }
  }
  r.q_mean = q_sum.value() / static_cast<double>(m.tets.size());
  return r;
}

}  // namespace tetfront
