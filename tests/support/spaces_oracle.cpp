#include "spaces_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace afpack::oracle {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct Contact {
  double s;  // edge + t along the element's walk
  Vec2 p;
  int link, partner;
};
struct Element {
  std::vector<Vec2> walk;  // void on the left: rings as stored, polygons clockwise
  std::vector<Contact> contacts;
};

// Nearest points of element x's boundary (edge range [x0, x1)) and y's (all edges).
void nearest(const Element& x, int x0, int x1, const Element& y, Contact& cx, Contact& cy) {
  double best = HUGE_VAL;
  auto on_edge = [](const std::vector<Vec2>& w, int i, Vec2 p, double& s, Vec2& q) {
    const int n = static_cast<int>(w.size());
    const K::Segment_2 e(K::Point_2(w[i].x, w[i].y), K::Point_2(w[(i + 1) % n].x, w[(i + 1) % n].y));
    const K::Point_2 pp(p.x, p.y);
    const double d = CGAL::to_double(CGAL::squared_distance(pp, e));
    const Vec2 a = w[i], b = w[(i + 1) % n];
    double t = std::clamp(dot(p - a, b - a) / norm2(b - a), 0.0, 1.0);
    if (t >= 1) s = (i + 1) % n, q = b;
    else s = i + t, q = a + t * (b - a);
    return d;
  };
  const int nx = static_cast<int>(x.walk.size()), ny = static_cast<int>(y.walk.size());
  for (int j = 0; j < ny; ++j)
    for (int i = x0; i < x1; ++i) {
      double s;
      Vec2 q;
      const double d = on_edge(x.walk, i, y.walk[j], s, q);
      if (d < best) best = d, cx.s = s, cx.p = q, cy.s = j, cy.p = y.walk[j];
    }
  for (int i = x0; i <= std::min(x1, nx - 1 + (x1 - x0 == 1)); ++i)
    for (int j = 0; j < ny; ++j) {
      double s;
      Vec2 q;
      const double d = on_edge(y.walk, j, x.walk[i % nx], s, q);
      if (d < best) best = d, cx.s = i % nx, cx.p = x.walk[i % nx], cy.s = s, cy.p = q;
    }
}

struct Spaces {
  std::vector<Element> elems;
  std::vector<std::pair<int, int>> seg_edge;  // wall segment -> (ring element, edge)
  int rings = 0;
  Vec2 origin;
  double same = 0;  // two touches of one element this close are one point

  Spaces(const Domain& d, const std::vector<std::vector<Vec2>>& particles) {
    Vec2 lo, hi;
    d.bbox(lo, hi);
    origin = 0.5 * (lo + hi);
    same = 1e-9 * norm(hi - lo);
    for (const Region& rg : d.regions)
      for (std::size_t k = 0; k <= rg.holes.size(); ++k) {
        const Ring& r = k == 0 ? rg.outer : rg.holes[k - 1];
        for (std::size_t i = 0; i < r.size(); ++i) seg_edge.push_back({static_cast<int>(elems.size()), static_cast<int>(i)});
        elems.push_back({r, {}});
      }
    rings = static_cast<int>(elems.size());
    for (const auto& p : particles) add_polygon(p);
  }
  int add_polygon(const std::vector<Vec2>& p) {
    elems.push_back({std::vector<Vec2>(p.rbegin(), p.rend()), {}});
    return static_cast<int>(elems.size()) - 1;
  }
  int link_count = 0;
  // Links the polygon to its two sources; two touches of one element at one point (a
  // corner vertex of two walls) are one link.
  void link(int poly_elem, const std::array<int, 2>& src) {
    int first_e = -1;
    Vec2 first_p;
    for (int source : src) {
      int e, x0, x1;
      if (source >= 0) e = rings + source, x0 = 0, x1 = static_cast<int>(elems[rings + source].walk.size());
      else e = seg_edge[-1 - source].first, x0 = seg_edge[-1 - source].second, x1 = x0 + 1;
      Contact cs, cq;
      nearest(elems[e], x0, x1, elems[poly_elem], cs, cq);
      if (e == first_e && norm(cs.p - first_p) <= same) return;
      first_e = e, first_p = cs.p;
      cs.link = cq.link = link_count++;
      cs.partner = poly_elem, cq.partner = e;
      elems[e].contacts.push_back(cs);
      elems[poly_elem].contacts.push_back(cq);
    }
  }

  // Arcs: (element, index of its starting contact), or (element, -1) for no contact.
  struct Trace {
    std::vector<std::vector<int>> cycle_of;  // per element, per arc
    std::vector<long double> area;
  };
  Trace trace() {
    for (Element& e : elems)
      std::sort(e.contacts.begin(), e.contacts.end(),
                [](const Contact& a, const Contact& b) { return a.s != b.s ? a.s < b.s : a.link < b.link; });
    Trace t;
    t.cycle_of.resize(elems.size());
    for (std::size_t i = 0; i < elems.size(); ++i) t.cycle_of[i].assign(std::max<std::size_t>(1, elems[i].contacts.size()), -1);
    auto contact_index = [&](int e, int link) {
      const auto& c = elems[e].contacts;
      for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k].link == link) return static_cast<int>(k);
      return -1;
    };
    for (std::size_t e0 = 0; e0 < elems.size(); ++e0)
      for (std::size_t a0 = 0; a0 < t.cycle_of[e0].size(); ++a0) {
        if (t.cycle_of[e0][a0] >= 0) continue;
        const int id = static_cast<int>(t.area.size());
        std::vector<Vec2> pts;
        int e = static_cast<int>(e0), a = static_cast<int>(a0);
        while (t.cycle_of[e][a] < 0) {
          t.cycle_of[e][a] = id;
          const Element& el = elems[e];
          const int n = static_cast<int>(el.walk.size());
          if (el.contacts.empty()) {
            pts = el.walk;
            break;
          }
          const int m = static_cast<int>(el.contacts.size());
          const Contact& c0 = el.contacts[a];
          const Contact& c1 = el.contacts[(a + 1) % m];
          // The polyline from c0 forward along the walk to c1.
          pts.push_back(c0.p);
          const int i0 = std::min(n - 1, static_cast<int>(c0.s)), i1 = std::min(n - 1, static_cast<int>(c1.s));
          if (!(m > 1 && i0 == i1 && c1.s >= c0.s)) {
            int steps = (i1 - i0 + n) % n;
            if (steps == 0) steps = n;
            for (int k = 1; k <= steps; ++k) pts.push_back(el.walk[(i0 + k) % n]);
          }
          pts.push_back(c1.p);
          e = c1.partner;
          a = contact_index(e, c1.link);
        }
        long double s = 0;
        for (std::size_t k = 0; k < pts.size(); ++k) {
          const Vec2 p = pts[k] - origin, q = pts[(k + 1) % pts.size()] - origin;
          s += static_cast<long double>(p.x) * q.y - static_cast<long double>(p.y) * q.x;
        }
        t.area.push_back(s / 2);
      }
    return t;
  }
};

}  // namespace

std::vector<double> space_cycle_areas(const Domain& d, const std::vector<std::vector<Vec2>>& particles,
                                      const std::vector<std::array<int, 2>>& sources) {
  Spaces sp(d, particles);
  for (std::size_t k = 0; k < particles.size(); ++k) sp.link(sp.rings + static_cast<int>(k), sources[k]);
  const auto t = sp.trace();
  std::vector<double> out(t.area.begin(), t.area.end());
  std::sort(out.begin(), out.end());
  return out;
}

double density_score(const Domain& d, const std::vector<std::vector<Vec2>>& particles,
                     const std::vector<std::array<int, 2>>& sources, const std::vector<Vec2>& q, int a, int b,
                     double no_cut) {
  Spaces sp(d, particles);
  for (std::size_t k = 0; k < particles.size(); ++k) sp.link(sp.rings + static_cast<int>(k), sources[k]);
  const int qe = sp.add_polygon(q);
  sp.link(qe, {a, b});
  const auto t = sp.trace();
  const int c1 = t.cycle_of[qe][0], c2 = t.cycle_of[qe].back();
  if (c1 == c2) return t.area[c1] > 0 ? static_cast<double>(t.area[c1]) : no_cut;
  double best = HUGE_VAL;
  const long double tol = 1e-12L * (std::fabs(t.area[c1]) + std::fabs(t.area[c2]) + 1);
  for (int c : {c1, c2})
    if (t.area[c] > -tol) best = std::min(best, std::max(0.0, static_cast<double>(t.area[c])));
  return best < HUGE_VAL ? best : no_cut;
}

}  // namespace afpack::oracle
