#include "analytic/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace kubir::support {

namespace {

using Eigen::Vector2d;

// > 0 when o -> a -> b turns counter-clockwise, 0 when collinear
double Cross2(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double SegmentDistance(const Vector2d& p, const Vector2d& a,
                       const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t =
      len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

int ConvexHull(Vector2d* pts, int n, Vector2d* hull) {
  if (n < 0 || n > kMaxHullPoints) {
    throw std::invalid_argument("support::ConvexHull: " + std::to_string(n) +
                                " points, at most " +
                                std::to_string(kMaxHullPoints));
  }
  // insertion sort by (x, y) (n is small), dropping repeated points
  int m = 0;
  for (int i = 0; i < n; ++i) {
    int j = m;
    while (j > 0 &&
           (pts[i].x() < pts[j - 1].x() ||
            (pts[i].x() == pts[j - 1].x() && pts[i].y() < pts[j - 1].y()))) {
      --j;
    }
    if (j > 0 && pts[i] == pts[j - 1]) continue;
    const Vector2d p = pts[i];
    for (int k = m; k > j; --k) pts[k] = pts[k - 1];
    pts[j] = p;
    ++m;
  }
  if (m <= 1) {
    if (m == 1) hull[0] = pts[0];
    return m;
  }
  // lower chain left to right, then upper chain back; a chain keeps only
  // strict left turns, so collinear points drop out
  Vector2d h[kMaxHullPoints + 1];
  int k = 0;
  for (int i = 0; i < m; ++i) {
    while (k >= 2 && Cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (int i = m - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && Cross2(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  const int size = k - 1;  // the last point repeats the first
  for (int i = 0; i < size; ++i) hull[i] = h[i];
  return size;
}

double SignedMargin(const Vector2d& p, const Vector2d* poly, int n) {
  if (n <= 0) return -std::numeric_limits<double>::infinity();
  double dist = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (int i = 0; i < n; ++i) {
    const Vector2d& a = poly[i];
    const Vector2d& b = poly[(i + 1) % n];
    dist = std::min(dist, SegmentDistance(p, a, b));
    if (Cross2(a, b, p) < 0) inside = false;
  }
  return inside ? dist : -dist;
}

}  // namespace kubir::support
