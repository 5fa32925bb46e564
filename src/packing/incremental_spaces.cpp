#include "afpack/packing/incremental_spaces.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace afpack {

namespace {

int floor_edge(double s, int n) { return std::min(n - 1, std::max(0, static_cast<int>(s))); }

// The nearest point of edge i of walk a to point p: (parameter, point). Indices wrap
// without an integer division (next_index, wrap_index): the scans of touch() call it for
// every vertex and edge pair.
std::pair<double, Vec2> nearest_on_edge(const std::vector<Vec2>& a, int i, Vec2 p) {
  const int n = static_cast<int>(a.size());
  const Vec2 u = a[i], w = a[next_index(i, n)], d = w - u;
  const double l2 = norm2(d);
  double t = l2 > 0 ? std::clamp(dot(p - u, d) / l2, 0.0, 1.0) : 0.0;
  if (t >= 1) return {static_cast<double>(next_index(i, n)), w};
  return {i + t, u + t * d};
}

}  // namespace

void Incremental_spaces::walk_into(const Vec2* v, int n, bool reverse, Element& e) const {
  e.v.resize(n);
  for (int i = 0; i < n; ++i) e.v[i] = v[reverse ? n - 1 - i : i] - m_origin;
  e.pre.assign(n + 1, 0.0);
  for (int k = 0; k < n; ++k) e.pre[k + 1] = e.pre[k] + cross(e.v[k], e.v[(k + 1) % n]);
}

Incremental_spaces::Element Incremental_spaces::walk_of(const Vec2* v, int n, bool reverse) const {
  Element e;
  walk_into(v, n, reverse, e);
  return e;
}

int Incremental_spaces::add_element(Element e) {
  const int n = static_cast<int>(e.v.size());
  Arc a;
  a.elem = static_cast<int>(m_elems.size());
  a.whole = true;
  a.val = e.pre[n];
  e.loop = new_arc(a);
  m_elems.push_back(std::move(e));
  return m_arcs[m_elems.back().loop].elem;
}

int Incremental_spaces::add_ring(const std::vector<Vec2>& ring) {
  return add_element(walk_of(ring.data(), static_cast<int>(ring.size()), false));
}

// Twice the shoelace area of element e's walk from p0 (parameter s0) forward to p1 (s1).
double Incremental_spaces::arc_value(const Element& e, double s0, Vec2 p0, double s1, Vec2 p1, bool whole) const {
  const int n = static_cast<int>(e.v.size());
  const int i0 = floor_edge(s0, n), i1 = floor_edge(s1, n);
  if (!whole && i0 == i1 && s1 >= s0) return cross(p0, p1);
  int steps = (i1 - i0 + n) % n;
  if (steps == 0) steps = n;
  // The steps - 1 whole edges from vertex k on, from the prefix sums (rings are long).
  const int k = (i0 + 1) % n, c = steps - 1;
  const double mid = k + c <= n ? e.pre[k + c] - e.pre[k] : e.pre[n] - e.pre[k] + e.pre[k + c - n];
  return cross(p0, e.v[k]) + mid + cross(e.v[i1], p1);
}

void Incremental_spaces::set_polygon(Poly_view q, Walk& w) const { walk_into(q.p, q.n, true, w.e); }

Incremental_spaces::Touch Incremental_spaces::touch(int e, int edge, const Walk& q) const {
  const std::vector<Vec2>& a = m_elems[e].v;
  const std::vector<Vec2>& w = q.e.v;  // clockwise
  const int na = static_cast<int>(a.size()), nw = static_cast<int>(w.size());
  const int e0 = edge >= 0 ? edge : 0, e1 = edge >= 0 ? edge + 1 : na;
  const int v1 = std::min(e1, na - 1 + (edge >= 0));  // the element's vertices: e0 .. v1 (mod na)
  // A bound on the nearest distance from one pair (the vertex of each side nearest the
  // other's vertex mean): a pair whose edge's disc lies farther cannot be the nearest,
  // so the scans below skip it and return what the full scans would, ties included.
  auto mean = [](const std::vector<Vec2>& v, int i0, int i1) {
    Vec2 m{0, 0};
    for (int i = i0; i <= i1; ++i) m = m + v[wrap_index(i, static_cast<int>(v.size()))];
    return (1.0 / (i1 - i0 + 1)) * m;
  };
  auto nearest_to = [](const std::vector<Vec2>& v, int i0, int i1, Vec2 p) {
    const int n = static_cast<int>(v.size());
    int best = i0;
    for (int i = i0; i <= i1; ++i)
      if (norm2(v[wrap_index(i, n)] - p) < norm2(v[wrap_index(best, n)] - p)) best = i;
    return wrap_index(best, n);
  };
  // Polygons of few vertices: the plain scans are cheaper than the bound.
  const bool prune = (e1 - e0) * nw > 64;
  double g2 = HUGE_VAL;
  if (prune) {
    const Vec2 pw = w[nearest_to(w, 0, nw - 1, mean(a, e0, v1))];
    for (int i = e0; i < e1; ++i) g2 = std::min(g2, norm2(nearest_on_edge(a, i, pw).second - pw));
    const Vec2 pa = a[nearest_to(a, e0, v1, mean(w, 0, nw - 1))];
    for (int j = 0; j < nw; ++j) g2 = std::min(g2, norm2(nearest_on_edge(w, j, pa).second - pa));
  }
  const double g = std::sqrt(g2) * (1 + 1e-9) + 1e-300;
  // Skip (p, edge i of v) when p is farther than g from every point of the edge (its
  // disc about the midpoint, radius half its length, grown by g).
  thread_local std::vector<double> reach_a, reach_w;
  auto reaches = [g](const std::vector<Vec2>& v, int i0, int i1, std::vector<double>& r) {
    r.resize(v.size());
    for (int i = i0; i < i1; ++i) {
      const double x = g + 0.5 * norm(v[next_index(i, static_cast<int>(v.size()))] - v[i]);
      r[i] = x * x * (1 + 1e-12);
    }
  };
  if (prune) {
    reaches(a, e0, e1, reach_a);
    reaches(w, 0, nw, reach_w);
  }
  auto far = [](const std::vector<Vec2>& v, const std::vector<double>& r, int i, Vec2 p) {
    return norm2(p - 0.5 * (v[i] + v[next_index(i, static_cast<int>(v.size()))])) > r[i];
  };
  Touch best;
  double d2 = HUGE_VAL;
  // q's vertices against the element's edges, then the element's vertices against q's
  // edges: the nearest pair of two convex boundaries (or a convex one and a wall) has a
  // vertex at one end.
  for (int j = 0; j < nw; ++j)
    for (int i = e0; i < e1; ++i) {
      if (prune && far(a, reach_a, i, w[j])) continue;
      const auto [s, p] = nearest_on_edge(a, i, w[j]);
      const double d = norm2(p - w[j]);
      if (d < d2) d2 = d, best = {s, static_cast<double>(j), p, w[j]};
    }
  for (int i = e0; i <= v1; ++i) {
    const int vi = wrap_index(i, na);
    for (int j = 0; j < nw; ++j) {
      if (prune && far(w, reach_w, j, a[vi])) continue;
      const auto [s, p] = nearest_on_edge(w, j, a[vi]);
      const double d = norm2(p - a[vi]);
      if (d < d2) d2 = d, best = {static_cast<double>(vi), s, a[vi], p};
    }
  }
  return best;
}

int Incremental_spaces::arc_at(int e, double s) const {
  const Element& el = m_elems[e];
  if (el.loop >= 0) return el.loop;
  auto it = el.arcs.upper_bound({s, UINT32_MAX});
  if (it == el.arcs.begin()) it = el.arcs.end();
  return std::prev(it)->second;
}

std::pair<double, double> Incremental_spaces::parts(int u, double s, Vec2 p) const {
  const Arc& a = m_arcs[u];
  const Element& el = m_elems[a.elem];
  if (el.loop == u) return {arc_value(el, s, p, s, p, true), 0.0};
  return {arc_value(el, a.s0, a.p0, s, p, false), arc_value(el, s, p, a.s1, a.p1, a.whole && s == a.s0)};
}

std::pair<int, int> Incremental_spaces::cut(int u, double s, Vec2 p) {
  Element& el = m_elems[m_arcs[u].elem];
  if (el.loop == u) {  // the first link: the whole boundary from p back to p
    Arc& a = m_arcs[u];
    a.s0 = a.s1 = s;
    a.p0 = a.p1 = p;
    el.loop = -1;
    el.arcs.emplace(std::make_pair(s, m_seq++), u);
    return {u, u};
  }
  Arc w;
  {
    Arc& a = m_arcs[u];
    w.elem = a.elem;
    w.s0 = s, w.p0 = p, w.s1 = a.s1, w.p1 = a.p1;
    w.whole = a.whole && s == a.s0;
    a.s1 = s, a.p1 = p, a.whole = false;
    a.val = arc_value(el, a.s0, a.p0, a.s1, a.p1, false);
    w.val = arc_value(el, w.s0, w.p0, w.s1, w.p1, w.whole);
  }
  pull_up(u);
  const int wi = new_arc(w);
  const auto [l, r] = split(root(u), index(u) + 1);
  merge(merge(l, wi), r);
  el.arcs.emplace(std::make_pair(s, m_seq++), wi);
  return {u, wi};
}

void Incremental_spaces::link(int ex, double sx, Vec2 px, int ey, double sy, Vec2 py) {
  const int x1 = cut(arc_at(ex, sx), sx, px).first;
  const int y1 = cut(arc_at(ey, sy), sy, py).first;
  // Swap the successors of x1 and y1 (each cycle rotated to end at its arc).
  auto to_back = [&](int x) {
    const auto [l, r] = split(root(x), index(x) + 1);
    return merge(r, l);
  };
  if (root(x1) == root(y1)) {
    const int t = to_back(x1);  // [succ(x1) ... y1, succ(y1) ... x1]
    split(t, index(y1) + 1);
  } else {
    merge(to_back(x1), to_back(y1));
  }
}

int Incremental_spaces::insert(int ea, const Touch& ta, int eb, const Touch& tb, const Walk& w) {
  const int e = add_element(w.e);
  link(e, ta.s_q, ta.p_q, ea, ta.s_elem, ta.p_elem);
  if (!one_point(ea, ta, eb, tb)) link(e, tb.s_q, tb.p_q, eb, tb.s_elem, tb.p_elem);
  return e;
}

double Incremental_spaces::score(int ea, const Touch& ta, int eb, const Touch& tb, double no_cut, const Walk& q) const {
  const Element& w = q.e;
  const double q_ab = arc_value(w, ta.s_q, ta.p_q, tb.s_q, tb.p_q, false);  // q's arc from a to b
  const double q_ba = arc_value(w, tb.s_q, tb.p_q, ta.s_q, ta.p_q, false);
  const int ua = arc_at(ea, ta.s_elem), ub = arc_at(eb, tb.s_elem);
  const int ra = root(ua), rb = root(ub);
  const double ta_sum = m_arcs[ra].sum;
  if (one_point(ea, ta, eb, tb)) {  // one link: q joins its source's cycle, nothing is cut off
    const double left = 0.5 * (ta_sum + w.pre.back());
    return left > 0 ? left : no_cut;
  }
  if (ra != rb) {  // two cycles merge: nothing is cut off
    const double left = 0.5 * (ta_sum + m_arcs[rb].sum + q_ab + q_ba);
    return left > 0 ? left : no_cut;
  }
  double c1, c2;  // twice the areas of the two new cycles
  if (ua != ub) {
    const auto [a1, a2] = parts(ua, ta.s_elem, ta.p_elem);
    const auto [b1, b2] = parts(ub, tb.s_elem, tb.p_elem);
    const double pa = prefix(ua), pb = prefix(ub), va = m_arcs[ua].val;
    const double x = index(ua) < index(ub) ? pb - pa - va : ta_sum - (pa + va) + pb;  // after a, before b
    const double y = ta_sum - va - m_arcs[ub].val - x;
    c1 = a1 + q_ab + b2 + y;
    c2 = b1 + q_ba + a2 + x;
  } else {  // both touches on one arc of one ring
    const Arc& u = m_arcs[ua];
    const Element& el = m_elems[u.elem];
    const double n = static_cast<double>(el.v.size());
    const bool unlinked = el.loop == ua;
    const double s0 = unlinked ? ta.s_elem : u.s0;
    const double da = std::fmod(ta.s_elem - s0 + n, n), db = std::fmod(tb.s_elem - s0 + n, n);
    const double rest = ta_sum - u.val;
    if (da <= db) {
      const double start = unlinked ? 0 : arc_value(el, u.s0, u.p0, ta.s_elem, ta.p_elem, false);
      const Vec2 p1 = unlinked ? ta.p_elem : u.p1;
      const double s1 = unlinked ? ta.s_elem : u.s1;
      c1 = q_ba + arc_value(el, ta.s_elem, ta.p_elem, tb.s_elem, tb.p_elem, false);
      c2 = q_ab + arc_value(el, tb.s_elem, tb.p_elem, s1, p1, (unlinked || u.whole) && db == 0) + rest + start;
    } else {
      c1 = q_ab + arc_value(el, tb.s_elem, tb.p_elem, ta.s_elem, ta.p_elem, false);
      c2 = q_ba + arc_value(el, ta.s_elem, ta.p_elem, u.s1, u.p1, false) + rest +
           arc_value(el, u.s0, u.p0, tb.s_elem, tb.p_elem, false);
    }
  }
  // A space is a positive cycle; a negative one outlines obstacles (roundoff: -tol).
  const double tol = 1e-12 * (std::fabs(c1) + std::fabs(c2) + 1);
  double best = HUGE_VAL;
  for (double c : {c1, c2})
    if (c > -tol) best = std::min(best, std::max(0.0, 0.5 * c));
  return best < HUGE_VAL ? best : no_cut;
}

double Incremental_spaces::largest_adjacent(int e) const {
  const Element& el = m_elems[e];
  double best = 0;
  if (el.loop >= 0) return std::max(0.0, 0.5 * m_arcs[root(el.loop)].sum);
  for (const auto& [key, u] : el.arcs) best = std::max(best, 0.5 * m_arcs[root(u)].sum);
  return best;
}

std::vector<double> Incremental_spaces::cycle_areas() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < m_arcs.size(); ++i)
    if (m_arcs[i].par < 0) out.push_back(0.5 * m_arcs[i].sum);
  return out;
}

// ---- the treap -------------------------------------------------------------------------

int Incremental_spaces::new_arc(const Arc& a) {
  Arc x = a;
  m_rng = m_rng * 6364136223846793005ull + 1442695040888963407ull;  // deterministic priorities
  x.prio = static_cast<std::uint32_t>(m_rng >> 32);
  x.l = x.r = x.par = -1;
  x.cnt = 1;
  x.sum = x.val;
  m_arcs.push_back(x);
  return static_cast<int>(m_arcs.size()) - 1;
}

void Incremental_spaces::pull(int x) {
  Arc& a = m_arcs[x];
  a.cnt = 1;
  a.sum = a.val;
  if (a.l >= 0) a.cnt += m_arcs[a.l].cnt, a.sum = m_arcs[a.l].sum + a.sum, m_arcs[a.l].par = x;
  if (a.r >= 0) a.cnt += m_arcs[a.r].cnt, a.sum += m_arcs[a.r].sum, m_arcs[a.r].par = x;
}

void Incremental_spaces::pull_up(int x) {
  for (; x >= 0; x = m_arcs[x].par) pull(x);
}

int Incremental_spaces::root(int x) const {
  while (m_arcs[x].par >= 0) x = m_arcs[x].par;
  return x;
}

int Incremental_spaces::index(int x) const {
  int i = m_arcs[x].l >= 0 ? m_arcs[m_arcs[x].l].cnt : 0;
  for (int p = m_arcs[x].par; p >= 0; x = p, p = m_arcs[p].par)
    if (m_arcs[p].r == x) i += 1 + (m_arcs[p].l >= 0 ? m_arcs[m_arcs[p].l].cnt : 0);
  return i;
}

double Incremental_spaces::prefix(int x) const {
  double s = m_arcs[x].l >= 0 ? m_arcs[m_arcs[x].l].sum : 0;
  for (int p = m_arcs[x].par; p >= 0; x = p, p = m_arcs[p].par)
    if (m_arcs[p].r == x) s += m_arcs[p].val + (m_arcs[p].l >= 0 ? m_arcs[m_arcs[p].l].sum : 0);
  return s;
}

int Incremental_spaces::merge(int a, int b) {
  if (a < 0 || b < 0) {
    const int t = a < 0 ? b : a;
    if (t >= 0) m_arcs[t].par = -1;
    return t;
  }
  int t;
  if (m_arcs[a].prio > m_arcs[b].prio) {
    m_arcs[a].r = merge(m_arcs[a].r, b);
    t = a;
  } else {
    m_arcs[b].l = merge(a, m_arcs[b].l);
    t = b;
  }
  pull(t);
  m_arcs[t].par = -1;
  return t;
}

std::pair<int, int> Incremental_spaces::split(int t, int k) {
  if (t < 0) return {-1, -1};
  Arc& a = m_arcs[t];
  const int lc = a.l >= 0 ? m_arcs[a.l].cnt : 0;
  std::pair<int, int> out;
  if (k <= lc) {
    const auto [l, r] = split(a.l, k);
    m_arcs[t].l = r;
    pull(t);
    out = {l, t};
  } else {
    const auto [l, r] = split(a.r, k - lc - 1);
    m_arcs[t].r = l;
    pull(t);
    out = {t, r};
  }
  if (out.first >= 0) m_arcs[out.first].par = -1;
  if (out.second >= 0) m_arcs[out.second].par = -1;
  return out;
}

}  // namespace afpack
