// Seeded generators of random and near-degenerate predicate inputs, shared by the unit tests,
// `tetfront selftest` and the benchmarks: points on lines, planes, circles and spheres, exactly
// (small lattices) or up to rounding, perturbed by a few ulps, scaled to extreme magnitudes.
#pragma once

#include <array>
#include <random>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront::check {

using Rng = std::mt19937_64;

double uniform(Rng& r, double lo, double hi);
int uniform_int(Rng& r, int lo, int hi);

/// x moved by k ulps (k may be negative).
double ulps(double x, int k);
/// x moved by a random -4..4 ulps with probability p.
double jiggle(Rng& r, double x, double p = 0.5);

Point2 random2(Rng& r);  // uniform in [-1, 1]^2
Point3 random3(Rng& r);  // uniform in [-1, 1]^3

/// Lattice points on x^2 + y^2 = r2, and on x^2 + y^2 + z^2 = r2.
std::vector<std::array<int, 2>> circle_lattice(int r2);
std::vector<std::array<int, 3>> sphere_lattice(int r2);

/// n points on a line / plane / circle / sphere: half the time exact lattice points, half the
/// time rounded points of a random one.
std::vector<Point2> near_line(Rng& r, int n);
std::vector<Point3> near_plane(Rng& r, int n);
std::vector<Point2> near_circle(Rng& r, int n);
std::vector<Point3> near_sphere(Rng& r, int n);

/// Jiggles a random share (0, 1/4 or 1/2) of the points by a few ulps, then scales all of them
/// by one power of two: mostly 1, often near 1e-150 or 1e+150.
std::vector<Point2> finish(Rng& r, std::vector<Point2> pts);
std::vector<Point3> finish(Rng& r, std::vector<Point3> pts);

}  // namespace tetfront::check
