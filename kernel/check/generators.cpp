#include "generators.hpp"

#include <cmath>

namespace tetfront::check {

double uniform(Rng& r, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(r);
}
int uniform_int(Rng& r, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(r); }

double ulps(double x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, INFINITY);
  for (; k < 0; ++k) x = std::nextafter(x, -INFINITY);
  return x;
}

double jiggle(Rng& r, double x, double p) {
  if (uniform(r, 0, 1) >= p) return x;
  return ulps(x, uniform_int(r, -4, 4));
}

Point2 random2(Rng& r) { return {uniform(r, -1, 1), uniform(r, -1, 1)}; }
Point3 random3(Rng& r) { return {uniform(r, -1, 1), uniform(r, -1, 1), uniform(r, -1, 1)}; }

std::vector<std::array<int, 2>> circle_lattice(int r2) {
  std::vector<std::array<int, 2>> out;
  const int r = static_cast<int>(std::sqrt(r2)) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      if (x * x + y * y == r2) out.push_back({x, y});
  return out;
}

std::vector<std::array<int, 3>> sphere_lattice(int r2) {
  std::vector<std::array<int, 3>> out;
  const int r = static_cast<int>(std::sqrt(r2)) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (x * x + y * y + z * z == r2) out.push_back({x, y, z});
  return out;
}

std::vector<Point2> near_line(Rng& r, int n) {
  std::vector<Point2> pts;
  if (uniform_int(r, 0, 1) == 0) {
    const Point2 a{double(uniform_int(r, -20, 20)), double(uniform_int(r, -20, 20))};
    const Point2 d{double(uniform_int(r, -5, 5)), double(uniform_int(r, -5, 5) | 1)};
    for (int i = 0; i < n; ++i) {
      const double k = uniform_int(r, -10, 10);
      pts.push_back({a.x + k * d.x, a.y + k * d.y});
    }
  } else {
    const Point2 a = random2(r), b = random2(r);
    for (int i = 0; i < n; ++i) {
      const double t = uniform(r, -2, 2);
      pts.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return pts;
}

std::vector<Point3> near_plane(Rng& r, int n) {
  std::vector<Point3> pts;
  if (uniform_int(r, 0, 1) == 0) {
    auto iv = [&] {
      return Point3{double(uniform_int(r, -4, 4)), double(uniform_int(r, -4, 4)),
                    double(uniform_int(r, -4, 4))};
    };
    const Point3 a = iv(), e1 = iv(), e2 = iv();
    for (int k = 0; k < n; ++k) {
      const double i = uniform_int(r, -6, 6), j = uniform_int(r, -6, 6);
      pts.push_back({a.x + i * e1.x + j * e2.x, a.y + i * e1.y + j * e2.y,
                     a.z + i * e1.z + j * e2.z});
    }
  } else {
    const Point3 a = random3(r), b = random3(r), c = random3(r);
    for (int k = 0; k < n; ++k) {
      const double s = uniform(r, -2, 2), t = uniform(r, -2, 2);
      pts.push_back({a.x + s * (b.x - a.x) + t * (c.x - a.x),
                     a.y + s * (b.y - a.y) + t * (c.y - a.y),
                     a.z + s * (b.z - a.z) + t * (c.z - a.z)});
    }
  }
  return pts;
}

std::vector<Point2> near_circle(Rng& r, int n) {
  static const auto lattice = circle_lattice(65);  // 16 points
  std::vector<Point2> pts;
  if (uniform_int(r, 0, 1) == 0) {
    const double ox = uniform_int(r, -50, 50), oy = uniform_int(r, -50, 50);
    for (int i = 0; i < n; ++i) {
      const auto& p = lattice[uniform_int(r, 0, int(lattice.size()) - 1)];
      pts.push_back({ox + p[0], oy + p[1]});
    }
  } else {
    const Point2 c = random2(r);
    const double rad = uniform(r, 0.1, 2);
    for (int i = 0; i < n; ++i) {
      const double t = uniform(r, 0, 6.283185307179586);
      pts.push_back({c.x + rad * std::cos(t), c.y + rad * std::sin(t)});
    }
  }
  return pts;
}

std::vector<Point3> near_sphere(Rng& r, int n) {
  static const auto lattice = sphere_lattice(27);  // 56 points
  std::vector<Point3> pts;
  if (uniform_int(r, 0, 1) == 0) {
    const double ox = uniform_int(r, -50, 50), oy = uniform_int(r, -50, 50),
                 oz = uniform_int(r, -50, 50);
    for (int i = 0; i < n; ++i) {
      const auto& p = lattice[uniform_int(r, 0, int(lattice.size()) - 1)];
      pts.push_back({ox + p[0], oy + p[1], oz + p[2]});
    }
  } else {
    const Point3 c = random3(r);
    const double rad = uniform(r, 0.1, 2);
    for (int i = 0; i < n; ++i) {
      Point3 d;
      double len;
      do {
        d = random3(r);
        len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      } while (len < 0.1);
      pts.push_back({c.x + rad * d.x / len, c.y + rad * d.y / len, c.z + rad * d.z / len});
    }
  }
  return pts;
}

namespace {

int random_scale(Rng& r) {
  // 2^-500 is about 3e-151, 2^500 about 3e+150.
  static constexpr int kScales[] = {0, 0, 0, 0, -500, -498, -497, 497, 498, 500, -60, 60};
  return kScales[uniform_int(r, 0, 11)];
}

Point2 jig(Rng& r, Point2 p) { return {jiggle(r, p.x), jiggle(r, p.y)}; }
Point3 jig(Rng& r, Point3 p) { return {jiggle(r, p.x), jiggle(r, p.y), jiggle(r, p.z)}; }
Point2 scaled(Point2 p, int e) { return {std::ldexp(p.x, e), std::ldexp(p.y, e)}; }
Point3 scaled(Point3 p, int e) {
  return {std::ldexp(p.x, e), std::ldexp(p.y, e), std::ldexp(p.z, e)};
}

template <class P>
std::vector<P> finish_impl(Rng& r, std::vector<P> pts) {
  const int e = random_scale(r);
  const double share = uniform_int(r, 0, 2) * 0.25;
  for (auto& p : pts) {
    if (share > 0 && uniform(r, 0, 1) < share) p = jig(r, p);
    p = scaled(p, e);
  }
  return pts;
}

}  // namespace

std::vector<Point2> finish(Rng& r, std::vector<Point2> pts) { return finish_impl(r, std::move(pts)); }
std::vector<Point3> finish(Rng& r, std::vector<Point3> pts) { return finish_impl(r, std::move(pts)); }

}  // namespace tetfront::check
