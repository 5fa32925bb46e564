#include "afpack/stats/empty_disc.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace afpack {

namespace {

// Signed distance from q to the convex CCW polygon p: minus the distance to its
// boundary inside (the nearest edge line), the distance to it outside. 1-Lipschitz, so
// cells deep inside a particle are pruned by it as well as empty ones are found.
double signed_polygon_distance(Vec2 q, Poly_view p) {
  double depth = HUGE_VAL;
  bool inside = true;
  for (int i = 0; i < p.n && inside; ++i) {
    const Vec2 t = p[(i + 1) % p.n] - p[i];
    const double c = cross(t, q - p[i]);
    inside = c >= 0;
    depth = std::min(depth, c / norm(t));
  }
  if (inside) return -depth;
  double best = HUGE_VAL;
  for (int i = 0; i < p.n; ++i) {
    const Vec2 a = p[i], t = p[(i + 1) % p.n] - a;
    const double l2 = norm2(t);
    const double u = l2 > 0 ? std::clamp(dot(q - a, t) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm2(q - (a + u * t)));
  }
  return std::sqrt(best);
}

struct Cell {
  Vec2 c;
  double half;  // half side
  double g;     // clearance value at c (>= true g)
  double upper() const { return g + half * std::sqrt(2.0) * (1 + 1e-15); }
  bool operator<(const Cell& o) const {  // max-heap on the upper bound, then position
    if (upper() != o.upper()) return upper() < o.upper();
    if (c.x != o.c.x) return c.x > o.c.x;
    return c.y > o.c.y;
  }
};

// Root square over the domain's bounding box.
Cell root(const Clearance_field& f) {
  Vec2 lo, hi;
  f.locator().domain().bbox(lo, hi);
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) * (1 + 1e-12);
  const Vec2 c = 0.5 * (lo + hi);
  return {c, half, f.eval(c)};
}

double margin(const Clearance_field& f) {
  Vec2 lo, hi;
  f.locator().domain().bbox(lo, hi);
  return 1e-12 * std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(hi.x), std::fabs(hi.y), f.locator().diameter()});
}

}  // namespace

Clearance_field::Clearance_field(const Domain_locator& loc, double cell) : m_loc(loc) {
  Vec2 lo, hi;
  loc.domain().bbox(lo, hi);
  m_grid.init(lo, hi, cell, std::int64_t(1) << 22);
}

void Clearance_field::update(const Obstacles& obs) {
  for (std::size_t i = m_obs.n; i < obs.n; ++i) {
    m_grid.insert(static_cast<int>(i), obs.centre[i]);
    m_rmax = std::max(m_rmax, static_cast<double>(obs.radius[i]));
  }
  m_obs = obs;
}

double Clearance_field::eval(Vec2 q, double stop_below) const {
  const int s = m_loc.side(q);
  if (s == 0) return 0;
  // Outside: minus the distance to the boundary, capped (a value >= the true g).
  if (s < 0) return -m_loc.distance(q, 4 * m_rmax + m_loc.grid().index().side());
  double lim = std::max(2 * m_rmax, m_loc.grid().index().side());
  for (;;) {
    // Particles first: most points lie inside one, which ends the search at once.
    double best = lim;
    bool done = false;
    if (m_obs.n > 0)
      m_grid.query(q, best + m_rmax, [&](int j) {
        if (done) return;
        const double reach = best + m_obs.radius[j];
        if (norm2(q - m_obs.centre[j]) >= reach * reach) return;
        best = std::min(best, signed_polygon_distance(q, m_obs.poly(j)));
        // Inside (or on) a particle: particles do not overlap, so this is the minimum.
        if (best <= 0 || best < stop_below) done = true;
      });
    if (done) return best;
    best = m_loc.distance(q, best);
    if (best < lim || lim >= m_loc.diameter()) return best;
    lim *= 4;
  }
}

Empty_disc largest_empty_disc(const Clearance_field& f, double tolerance) {
  Empty_disc r;
  const double eps = margin(f);
  tolerance = std::max(tolerance, 16 * eps);
  std::priority_queue<Cell> q;
  const Cell c0 = root(f);
  r.evaluations = 1;
  auto consider = [&](const Cell& c) {
    if (c.g > r.radius) {
      r.radius = c.g;
      r.centre = c.c;
    }
  };
  consider(c0);
  q.push(c0);
  while (!q.empty()) {
    const Cell top = q.top();
    if (top.upper() <= r.radius + tolerance) break;
    q.pop();
    const double h = 0.5 * top.half;
    for (int k = 0; k < 4; ++k) {
      const Vec2 c{top.c.x + (k & 1 ? h : -h), top.c.y + (k & 2 ? h : -h)};
      const Cell ch{c, h, f.eval(c)};
      ++r.evaluations;
      consider(ch);
      if (ch.upper() > r.radius + tolerance) q.push(ch);
    }
  }
  r.upper = std::max(q.empty() ? r.radius : q.top().upper(), r.radius) + eps;
  r.radius = std::max(0.0, r.radius - eps);
  return r;
}

std::vector<Room> find_room(const Clearance_field& f, double threshold, long* evaluations) {
  std::vector<Room> out;
  const double resolution = room_resolution * threshold;
  long evals = 1;
  std::vector<Cell> stack{root(f)};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    if (c.g >= threshold) {
      out.push_back({c.c, c.g});
      continue;
    }
    if (c.upper() < threshold || c.half < resolution) continue;
    const double h = 0.5 * c.half;
    for (int k = 0; k < 4; ++k) {
      const Vec2 p{c.c.x + (k & 1 ? h : -h), c.c.y + (k & 2 ? h : -h)};
      // Below threshold - half-diagonal the child cannot reach the threshold: the
      // evaluation may stop as soon as it knows that.
      stack.push_back({p, h, f.eval(p, threshold - h * std::sqrt(2.0) * (1 + 1e-15))});
      ++evals;
    }
  }
  if (evaluations) *evaluations = evals;
  std::sort(out.begin(), out.end(), [](const Room& a, const Room& b) {
    if (a.clearance != b.clearance) return a.clearance > b.clearance;
    return a.centre.x != b.centre.x ? a.centre.x < b.centre.x : a.centre.y < b.centre.y;
  });
  return out;
}

}  // namespace afpack
