#include "gravity_oracle.h"

#include <algorithm>

#include "exact_convex.h"

namespace afpack::oracle {

namespace {

using Pt = EPoint;  // exact_convex.h's Epeck points and polygons
using Seg = Exact_kernel::Segment_2;
using Poly = EPoly;

void intersections(const std::vector<Pt>& l1, const std::vector<Pt>& l2, std::vector<Pt>& out) {
  for (std::size_t i = 0; i < l1.size(); ++i) {
    const Seg s1(l1[i], l1[(i + 1) % l1.size()]);
    for (std::size_t j = 0; j < l2.size(); ++j) {
      const Seg s2(l2[j], l2[(j + 1) % l2.size()]);
      if (!CGAL::do_intersect(s1, s2)) continue;
      const auto r = CGAL::intersection(s1, s2);
      if (const Pt* p = boost::get<Pt>(&*r)) out.push_back(*p);
      else if (const Seg* s = boost::get<Seg>(&*r)) {
        out.push_back(s->source());
        out.push_back(s->target());
      }
    }
  }
}

}  // namespace

Gravity_answer lowest_valid_position(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                                     const std::vector<Vec2>& offsets, Vec2 g, double stop_above, double lid) {
  return best_valid_position(
      domain, particles, offsets, [g](Vec2 c, int, int) { return -dot(c, g); }, g, stop_above, lid);
}

Gravity_answer best_valid_position(const Domain& domain, const std::vector<std::vector<Vec2>>& particles,
                                   const std::vector<Vec2>& offsets, const Position_key& key, Vec2 g,
                                   double stop_above, double lid) {
  // Sources: every boundary segment and every particle.
  std::vector<std::vector<Pt>> sources;
  for (const Region& rg : domain.regions) {
    auto add_ring = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        const Vec2 a = r[i], b = r[(i + 1) % r.size()];
        sources.push_back({Pt(a.x, a.y), Pt(b.x, b.y)});
      }
    };
    add_ring(rg.outer);
    for (const Ring& h : rg.holes) add_ring(h);
  }
  for (const auto& p : particles) {
    std::vector<Pt> v;
    for (const Vec2& x : p) v.push_back(Pt(x.x, x.y));
    sources.push_back(v);
  }
  std::vector<std::vector<Pt>> loci;
  for (const auto& s : sources) loci.push_back(minkowski_difference_hull(s, offsets));
  std::vector<Pt> pts;
  std::vector<std::pair<int, int>> from;
  for (std::size_t i = 0; i < loci.size(); ++i)
    for (std::size_t j = i + 1; j < loci.size(); ++j) {
      intersections(loci[i], loci[j], pts);
      from.resize(pts.size(), {static_cast<int>(i), static_cast<int>(j)});
    }
  Gravity_answer ans;
  ans.candidates = static_cast<long>(pts.size());
  auto height = [&](const Pt& p) { return -(CGAL::to_double(p.x()) * g.x + CGAL::to_double(p.y()) * g.y); };
  std::vector<double> keys(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    keys[i] = key({CGAL::to_double(pts[i].x()), CGAL::to_double(pts[i].y())}, from[i].first, from[i].second);
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });

  std::vector<Poly> outers;
  std::vector<std::vector<Poly>> holes;
  for (const Region& rg : domain.regions) {
    outers.push_back(exact_polygon(rg.outer));
    holes.emplace_back();
    for (const Ring& h : rg.holes) holes.back().push_back(exact_polygon(h));
  }
  std::vector<Poly> parts;
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (const auto& p : particles) {
    parts.push_back(exact_polygon(p));
    Vec2 lo = p[0], hi = p[0];
    for (const Vec2& v : p) lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)}, hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    boxes.push_back({lo, hi});
  }
  for (std::size_t idx : order) {
    const Pt& c = pts[idx];
    if (keys[idx] > stop_above) break;
    bool below_lid = true;
    for (const Vec2& o : offsets) below_lid = below_lid && height(Pt(c.x() + o.x, c.y() + o.y)) <= lid;
    if (!below_lid) continue;
    Poly q;
    Vec2 lo{HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL};
    for (const Vec2& o : offsets) {
      q.push_back(Pt(c.x() + o.x, c.y() + o.y));
      const Vec2 v{CGAL::to_double(c.x()) + o.x, CGAL::to_double(c.y()) + o.y};
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)}, hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
    bool ok = true;
    for (std::size_t k = 0; k < parts.size() && ok; ++k) {
      const double m = 1e-9 * (1 + std::fabs(lo.x) + std::fabs(lo.y));
      if (boxes[k].first.x > hi.x + m || boxes[k].second.x < lo.x - m || boxes[k].first.y > hi.y + m ||
          boxes[k].second.y < lo.y - m)
        continue;
      ok = !interiors_overlap(q, parts[k]);
    }
    if (!ok) continue;
    bool inside = false;
    for (std::size_t r = 0; r < outers.size() && !inside; ++r) inside = inside_closed_region(q, outers[r], holes[r]);
    if (!inside) continue;
    ans.found = true;
    ans.height = keys[idx];
    ans.c = {CGAL::to_double(c.x()), CGAL::to_double(c.y())};
    ans.source_a = from[idx].first;
    ans.source_b = from[idx].second;
    return ans;
  }
  return ans;
}

}  // namespace afpack::oracle
