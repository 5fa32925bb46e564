#include "afpack/geometry/gjk.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace afpack {

namespace {

struct Simplex_vertex {
  Vec2 w;      // a[ia] - b[ib]: a point of A (-) B
  int ia, ib;  // support indices, for the repeated-support termination
  double t;    // barycentric weight of w in the closest point
};

int support(Poly_view p, Vec2 d) {
  int best = 0;
  double bv = dot(p[0], d);
  for (int i = 1; i < p.n; ++i) {
    const double v = dot(p[i], d);
    if (v > bv) {
      bv = v;
      best = i;
    }
  }
  return best;
}

// Closest point of a segment simplex to the origin (Voronoi regions of the segment).
void solve2(Simplex_vertex* s, int& count) {
  const Vec2 e12 = s[1].w - s[0].w;
  const double d12_2 = -dot(s[0].w, e12), d12_1 = dot(s[1].w, e12);
  if (d12_2 <= 0) { s[0].t = 1; count = 1; return; }
  if (d12_1 <= 0) { s[0] = s[1]; s[0].t = 1; count = 1; return; }
  const double inv = 1 / (d12_1 + d12_2);
  s[0].t = d12_1 * inv;
  s[1].t = d12_2 * inv;
  count = 2;
}

// Closest point of a triangle simplex to the origin (Ericson, Real-Time Collision
// Detection §5.1.5, in the barycentric form Box2D uses). count == 3: origin inside.
void solve3(Simplex_vertex* s, int& count) {
  const Vec2 w1 = s[0].w, w2 = s[1].w, w3 = s[2].w;
  const Vec2 e12 = w2 - w1, e13 = w3 - w1, e23 = w3 - w2;
  const double d12_1 = dot(w2, e12), d12_2 = -dot(w1, e12);
  const double d13_1 = dot(w3, e13), d13_2 = -dot(w1, e13);
  const double d23_1 = dot(w3, e23), d23_2 = -dot(w2, e23);
  const double n123 = cross(e12, e13);
  const double d123_1 = n123 * cross(w2, w3), d123_2 = n123 * cross(w3, w1), d123_3 = n123 * cross(w1, w2);
  if (d12_2 <= 0 && d13_2 <= 0) { s[0].t = 1; count = 1; return; }
  if (d12_1 > 0 && d12_2 > 0 && d123_3 <= 0) {
    const double inv = 1 / (d12_1 + d12_2);
    s[0].t = d12_1 * inv; s[1].t = d12_2 * inv; count = 2; return;
  }
  if (d13_1 > 0 && d13_2 > 0 && d123_2 <= 0) {
    const double inv = 1 / (d13_1 + d13_2);
    s[0].t = d13_1 * inv; s[2].t = d13_2 * inv; s[1] = s[2]; count = 2; return;
  }
  if (d12_1 <= 0 && d23_2 <= 0) { s[0] = s[1]; s[0].t = 1; count = 1; return; }
  if (d13_1 <= 0 && d23_1 <= 0) { s[0] = s[2]; s[0].t = 1; count = 1; return; }
  if (d23_1 > 0 && d23_2 > 0 && d123_1 <= 0) {
    const double inv = 1 / (d23_1 + d23_2);
    s[1].t = d23_1 * inv; s[2].t = d23_2 * inv; s[0] = s[2]; count = 2; return;
  }
  const double inv = 1 / (d123_1 + d123_2 + d123_3);
  s[0].t = d123_1 * inv; s[1].t = d123_2 * inv; s[2].t = d123_3 * inv;
  count = 3;
}

Vec2 closest(const Simplex_vertex* s, int count) {
  Vec2 v{0, 0};
  for (int i = 0; i < count; ++i) v = v + s[i].t * s[i].w;
  return v;
}

}  // namespace

Gjk_result gjk_distance(Poly_view a, Poly_view b) {
  Simplex_vertex s[3];
  int count = 1;
  s[0] = {a[0] - b[0], 0, 0, 1};
  // Scale for the "origin on the simplex" test: a few ulps of the support values.
  double scale = 0;
  for (int i = 0; i < a.n; ++i) scale = std::max(scale, std::max(std::fabs(a[i].x), std::fabs(a[i].y)));
  for (int i = 0; i < b.n; ++i) scale = std::max(scale, std::max(std::fabs(b[i].x), std::fabs(b[i].y)));
  const double eps2 = (16 * DBL_EPSILON * scale) * (16 * DBL_EPSILON * scale);
  Gjk_result r;
  const int max_iter = 4 * (a.n + b.n) + 8;  // each step adds a new support pair
  for (r.iterations = 0; r.iterations < max_iter; ++r.iterations) {
    int save_a[3], save_b[3];
    const int save_count = count;
    for (int i = 0; i < count; ++i) { save_a[i] = s[i].ia; save_b[i] = s[i].ib; }
    if (count == 2) solve2(s, count);
    else if (count == 3) solve3(s, count);
    if (count == 3) { r.overlap = true; return r; }
    Vec2 d;  // search direction, towards the origin
    if (count == 1) d = -s[0].w;
    else {
      const Vec2 e = s[1].w - s[0].w;
      d = cross(e, -s[0].w) > 0 ? Vec2{-e.y, e.x} : Vec2{e.y, -e.x};
    }
    if (norm2(d) <= eps2) break;  // origin on the simplex: touching to rounding
    const int ia = support(a, d), ib = support(b, -d);
    bool repeated = false;
    for (int i = 0; i < save_count; ++i) repeated |= (save_a[i] == ia && save_b[i] == ib);
    if (repeated) break;
    s[count++] = {a[ia] - b[ib], ia, ib, 0};
  }
  const Vec2 v = closest(s, count);
  r.distance = norm(v);
  if (norm2(v) <= eps2) { r.overlap = true; r.distance = 0; }
  return r;
}

}  // namespace afpack
