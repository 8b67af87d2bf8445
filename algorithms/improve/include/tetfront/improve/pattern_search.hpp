// The pattern (compass) search that places a point where the worst tet on it is best: the
// Delaunay method's conformity recovery places its Steiner points with it, sliver removal its
// inner points.
#pragma once

#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// From x (its worst wx = worst(x, -inf)), steps of `step` along the six axes and along the
/// directions more(x, wx, step, dirs) appends (none: pass a no-op); a step that beats the
/// best so far is taken, else the step halves, until it is below `stop` or after
/// max_iterations. worst(y, floor) is the worst quality at y, or any value <= floor once it
/// is known to be <= floor. Returns the last x; wx is its worst.
template <class Worst, class More>
Point3 pattern_search(Point3 x, double& wx, double step, double stop, int max_iterations,
                      Worst&& worst, More&& more) {
  std::vector<Point3> dirs{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int it = 0; it < max_iterations && step > stop; ++it) {
    dirs.resize(6);
    more(x, wx, step, dirs);
    Point3 best = x;
    double wb = wx;
    for (const Point3& d : dirs) {
      const Point3 y{x.x + step * d.x, x.y + step * d.y, x.z + step * d.z};
      const double wy = worst(y, wb);
      if (wy > wb) wb = wy, best = y;
    }
    if (wb > wx) x = best, wx = wb;
    else step *= 0.5;
  }
  return x;
}

}  // namespace tetfront
