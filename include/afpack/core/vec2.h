// Plain double 2-vectors and polygon views: the storage format of every particle and
// boundary. Exact modes read these doubles as exact inputs (they never store
// constructed values), so no exact number grows along the front (CGAL-NOTES).
#pragma once
#include <algorithm>
#include <cmath>

namespace afpack {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm2(Vec2 a) { return dot(a, a); }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
/// The point of segment ab nearest to p (a when the segment is a point).
inline Vec2 nearest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 t = b - a;
  const double l2 = norm2(t), v = l2 > 0 ? dot(p - a, t) / l2 : 0.0;
  const double u = v < 0 ? 0.0 : (v > 1 ? 1.0 : v);
  return a + u * t;
}

/// Euclidean distance from p to the segment ab.
inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) { return norm(p - nearest_on_segment(p, a, b)); }

/// A read-only convex polygon: n >= 2 vertices, counter-clockwise. n == 2 is a segment
/// (a degenerate "2-gon"), which lets the locus and contact code treat walls and
/// particles with one code path (Xia Alg. 1 and Alg. 2 are then the same merge).
struct Poly_view {
  const Vec2* p = nullptr;
  int n = 0;
  const Vec2& operator[](int i) const { return p[i]; }
};

/// (i + 1) % n for 0 <= i < n, and i % n for 0 <= i < 2n, without a division: the
/// polygon loops' next vertex, where the modulo's integer division cost more than the
/// arithmetic of a pentagon's edge (a third of signed_polygon_distance).
inline int next_index(int i, int n) { return i + 1 < n ? i + 1 : 0; }
inline int wrap_index(int i, int n) { return i < n ? i : i - n; }

/// The gap between the polygon v and the segment ab when they do not cross: the nearest
/// points pair a vertex of one with an edge of the other (a fine curved ring touches a
/// particle's edge with its vertex).
/// The squared distances are compared and one root taken: the root is correctly rounded,
/// hence monotone, so this is the least of the distances bit for bit (a fit to a fine
/// curved ring asks for it at every step).
inline double polygon_segment_gap(Poly_view v, Vec2 a, Vec2 b) {
  double g2 = HUGE_VAL;
  for (int i = 0; i < v.n; ++i) {
    const Vec2 p = v[i], q = v[next_index(i, v.n)];
    g2 = std::min({g2, norm2(p - nearest_on_segment(p, a, b)), norm2(a - nearest_on_segment(a, p, q)),
                   norm2(b - nearest_on_segment(b, p, q))});
  }
  return std::sqrt(g2);
}

}  // namespace afpack
