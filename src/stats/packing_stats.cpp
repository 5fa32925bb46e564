#include "afpack/stats/packing_stats.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "afpack/core/shape.h"
#include "afpack/io/svg_plot.h"

namespace afpack {

namespace {

// Area of the polygon clipped to the strip lo <= dot(p, u) <= hi (Sutherland-Hodgman
// against two half-planes: exact area for any simple polygon, convex or not).
double strip_area(const Vec2* v, std::size_t n, Vec2 u, double lo, double hi) {
  std::vector<Vec2> a(v, v + n), b;
  for (int side = 0; side < 2; ++side) {
    b.clear();
    auto inside = [&](Vec2 p) { return side == 0 ? dot(p, u) >= lo : dot(p, u) <= hi; };
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Vec2 p = a[i], q = a[(i + 1) % a.size()];
      const bool ip = inside(p), iq = inside(q);
      if (ip) b.push_back(p);
      if (ip != iq) {
        const double lim = side == 0 ? lo : hi, dp = dot(p, u), dq = dot(q, u);
        const double t = (lim - dp) / (dq - dp);
        b.push_back(p + t * (q - p));
      }
    }
    a.swap(b);
    if (a.empty()) return 0;
  }
  return polygon_area({a.data(), static_cast<int>(a.size())});
}

}  // namespace

double ks_distance(const std::vector<double>& sorted, const std::function<double(double)>& F) {
  // sup |F_n - F| is reached at a sample value or just below one: compare both sides of
  // each distinct value (left limits through the next double down), so ties and a
  // requested step (a fixed size) are exact.
  const double n = static_cast<double>(sorted.size());
  double d = 0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double x = sorted[i];
    d = std::max({d, std::abs(static_cast<double>(j) / n - F(x)),
                  std::abs(static_cast<double>(i) / n - F(std::nextafter(x, -HUGE_VAL)))});
    i = j;
  }
  return d;
}

Packing_stats packing_stats(const Domain& d, const Polygon_list& ps, const Mesh& m, const Particle_params* req,
                            const std::vector<int>* shape, Vec2 gravity, const std::vector<double>* sizes) {
  Packing_stats s;
  const std::size_t n = ps.count();
  s.particles = n;
  std::vector<double> area(n), size(n);
  double mean_r = 0;
  s.angle_deg.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Poly_view p = ps.poly(k);
    area[k] = polygon_area(p);
    const Vec2 c = polygon_centroid(p);
    double r = 0;
    for (int i = 0; i < p.n; ++i) r = std::max(r, norm(p[i] - c));
    size[k] = sizes && k < sizes->size() ? (*sizes)[k] : r;
    mean_r += r;
    s.angle_deg[k] = principal_angle_deg(p);
  }
  mean_r = n ? mean_r / static_cast<double>(n) : 1;
  s.size_of = size;
  s.rose.assign(18, 0);
  for (double a : s.angle_deg)
    if (a >= 0) s.rose[std::min<std::size_t>(17, static_cast<std::size_t>(a / 10))] += 1;  // isotropic: no axis

  // Sizes: achieved and requested CDFs by number and by area.
  Size_stats& z = s.size;
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] < size[b]; });
  for (std::size_t k : order) z.sizes.push_back(size[k]);
  double lo = z.sizes.empty() ? 0 : z.sizes.front(), hi = z.sizes.empty() ? 1 : z.sizes.back();
  std::vector<double> fraction, area_factor;  // requested per shape
  if (req) {
    double ftot = 0;
    for (const auto& sh : req->shapes) ftot += sh.fraction;
    for (const auto& sh : req->shapes) {
      const Distribution& dist = sh.has_size ? sh.size : req->size;
      lo = std::min(lo, dist.min), hi = std::max(hi, dist.max);
      fraction.push_back(sh.fraction / ftot);
      // Area at size 1 (random shapes: a regular polygon of the mean vertex count).
      area_factor.push_back(sh.random_max > 0 ? polygon_area(make_regular((sh.random_min + sh.random_max) / 2).view())
                                              : polygon_area(sh.ref.view()));  // jittered: the regular one
    }
  }
  if (!(hi > lo)) lo *= 0.95, hi = hi * 1.05 + 1e-300;
  const int G = 256;
  for (int i = 0; i <= G; ++i) z.cdf_x.push_back(lo + (hi - lo) * i / G);
  // Achieved CDFs on the grid.
  {
    double atot = 0;
    for (std::size_t k = 0; k < n; ++k) atot += area[k];
    std::size_t j = 0;
    double acc = 0;
    for (double x : z.cdf_x) {
      while (j < n && z.sizes[j] <= x) acc += area[order[j]], ++j;
      z.achieved_number.push_back(n ? static_cast<double>(j) / static_cast<double>(n) : 0);
      z.achieved_area.push_back(atot > 0 ? acc / atot : 0);
    }
  }
  // Quantiles from the sample itself (the smallest size with at least that fraction below
  // or at it), by number and by area.
  if (n > 0) {
    auto by_number = [&](double q) { return z.sizes[std::min(n - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(n))) - (q > 0 ? 1 : 0))]; };
    z.d10 = by_number(0.1), z.d50 = by_number(0.5), z.d90 = by_number(0.9);
    double atot = 0;
    for (std::size_t k = 0; k < n; ++k) atot += area[k];
    double acc = 0;
    double* out[3] = {&z.d10_area, &z.d50_area, &z.d90_area};
    const double qs[3] = {0.1, 0.5, 0.9};
    int next = 0;
    for (std::size_t j = 0; j < n && next < 3; ++j) {
      acc += area[order[j]];
      while (next < 3 && acc >= qs[next] * atot) *out[next++] = z.sizes[j];
    }
    while (next < 3) *out[next++] = z.sizes.back();
  }
  if (req) {
    auto Fn = [&](double x) {
      double F = 0;
      for (std::size_t i = 0; i < req->shapes.size(); ++i)
        F += fraction[i] * (req->shapes[i].has_size ? req->shapes[i].size : req->size).cdf(x);
      return F;
    };
    // By area: F_A(x) = sum_i f_i a_i E_i[s^2; s <= x] / sum_i f_i a_i E_i[s^2], by a fine
    // trapezoid over the grid (a fixed size is a step: its mass goes to the first point past it).
    const int fine = 4096;
    std::vector<double> xs, Fa;
    double tot = 0;
    xs.push_back(lo), Fa.push_back(0);
    std::vector<double> Fi(req->shapes.size(), 0);
    for (std::size_t i = 0; i < Fi.size(); ++i) Fi[i] = (req->shapes[i].has_size ? req->shapes[i].size : req->size).cdf(lo);
    for (std::size_t i = 0; i < Fi.size(); ++i) tot += fraction[i] * area_factor[i] * lo * lo * Fi[i];
    Fa[0] = tot;
    for (int k = 1; k <= fine; ++k) {
      const double x = lo + (hi - lo) * k / fine, xm = x - 0.5 * (hi - lo) / fine;
      for (std::size_t i = 0; i < Fi.size(); ++i) {
        const double f = (req->shapes[i].has_size ? req->shapes[i].size : req->size).cdf(x);
        tot += fraction[i] * area_factor[i] * xm * xm * (f - Fi[i]);
        Fi[i] = f;
      }
      xs.push_back(x), Fa.push_back(tot);
    }
    for (double& f : Fa) f = tot > 0 ? f / tot : 0;
    auto FA = [&](double x) {
      const double t = std::clamp((x - lo) / (hi - lo) * fine, 0.0, static_cast<double>(fine));
      const int i = std::min(fine - 1, static_cast<int>(t));
      return Fa[i] + (t - i) * (Fa[i + 1] - Fa[i]);
    };
    for (double x : z.cdf_x) z.requested_number.push_back(Fn(x)), z.requested_area.push_back(FA(x));
    z.ks_number = ks_distance(z.sizes, Fn);
    // By area: the area-weighted empirical CDF against F_A.
    double atot = 0, acc = 0, dmax = 0;
    for (std::size_t k = 0; k < n; ++k) atot += area[k];
    for (std::size_t j = 0; j < n; ++j) {
      const double f = FA(z.sizes[j]);
      dmax = std::max(dmax, std::abs(f - acc / atot));
      acc += area[order[j]];
      dmax = std::max(dmax, std::abs(acc / atot - f));
    }
    z.ks_area = n ? dmax : -1;
    // Shapes: requested against achieved.
    double rq_area = 0;
    for (std::size_t i = 0; i < fraction.size(); ++i) {
      const Distribution& dist = req->shapes[i].has_size ? req->shapes[i].size : req->size;
      // E[s^2] by the same fine sum
      double e2 = 0, prev = dist.cdf(lo);
      for (int k = 1; k <= fine; ++k) {
        const double x = lo + (hi - lo) * k / fine, xm = x - 0.5 * (hi - lo) / fine, f = dist.cdf(x);
        e2 += xm * xm * (f - prev);
        prev = f;
      }
      if (dist.kind == Distribution::Kind::fixed) e2 = dist.a * dist.a;
      Packing_stats::Shape_row row;
      row.name = req->shapes[i].name;
      row.requested_number = fraction[i];
      row.requested_area = fraction[i] * area_factor[i] * e2;
      rq_area += row.requested_area;
      s.shapes.push_back(row);
    }
    for (auto& row : s.shapes) row.requested_area = rq_area > 0 ? row.requested_area / rq_area : 0;
    if (shape) {
      double atot2 = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const int sh = (*shape)[k];
        if (sh >= 0 && static_cast<std::size_t>(sh) < s.shapes.size()) s.shapes[sh].count++, s.shapes[sh].achieved_area += area[k];
        atot2 += area[k];
      }
      for (auto& row : s.shapes) {
        row.achieved_number = n ? static_cast<double>(row.count) / static_cast<double>(n) : 0;
        row.achieved_area = atot2 > 0 ? row.achieved_area / atot2 : 0;
      }
    }
  }

  // Contacts: coordination and the fabric of particle-particle normals.
  s.coordination = coordination(m);
  long nc = 0;
  for (const Contact& c : m.contacts) {
    if (c.j < 0) continue;
    ++nc;
    const double nx = c.normal.x, ny = c.normal.y;
    s.fabric[0][0] += nx * nx, s.fabric[0][1] += nx * ny, s.fabric[1][1] += ny * ny;
  }
  if (nc > 0)
    for (auto& r : s.fabric)
      for (double& v : r) v /= static_cast<double>(nc);
  s.fabric[1][0] = s.fabric[0][1];
  {
    const double a = s.fabric[0][0], b = s.fabric[0][1], c = s.fabric[1][1];
    const double mid = 0.5 * (a + c), rad = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    s.fabric_eig[0] = mid + rad, s.fabric_eig[1] = mid - rad;
    s.fabric_anisotropy = 2 * (s.fabric_eig[0] - s.fabric_eig[1]);
    double ang = 0.5 * std::atan2(2 * b, a - c) * 180 / M_PI;
    s.fabric_angle_deg = ang < 0 ? ang + 180 : ang;
  }
  int zmax = 0;
  for (int k : s.coordination) zmax = std::max(zmax, k), s.coordination_mean += k, s.rattlers += k < 2;
  s.coordination_mean = n ? s.coordination_mean / static_cast<double>(n) : 0;
  s.coordination_histogram.assign(zmax + 1, 0);
  for (int k : s.coordination) s.coordination_histogram[k]++;

  // Porosity profiles: along gravity (height = -g) and along x; bins of about 2 mean sizes.
  const double gl = norm(gravity);
  const Vec2 up = gl > 0 ? Vec2{-gravity.x / gl, -gravity.y / gl} : Vec2{0, 1};
  for (int axis = 0; axis < 2; ++axis) {
    const Vec2 u = axis == 0 ? up : (std::abs(up.y) > 0.5 ? Vec2{1, 0} : Vec2{0, 1});
    Packing_stats::Profile pr;
    pr.axis = axis == 0 ? "gravity" : (u.x > 0.5 ? "x" : "y");
    double t0 = 1e300, t1 = -1e300;
    for (const Region& g : d.regions)
      for (const Vec2& p : g.outer) t0 = std::min(t0, dot(p, u)), t1 = std::max(t1, dot(p, u));
    const int bins = std::max(1, static_cast<int>(std::round((t1 - t0) / (4 * mean_r))));
    pr.bin = (t1 - t0) / bins;
    std::vector<double> dom(bins, 0), sol(bins, 0);
    for (int b = 0; b < bins; ++b) {
      const double a = t0 + b * pr.bin, e = a + pr.bin;
      for (const Region& g : d.regions) {
        dom[b] += strip_area(g.outer.data(), g.outer.size(), u, a, e);
        for (const Ring& h : g.holes) dom[b] += strip_area(h.data(), h.size(), u, a, e);  // holes are CW: negative
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      const Poly_view p = ps.poly(k);
      double a = 1e300, e = -1e300;
      for (int i = 0; i < p.n; ++i) a = std::min(a, dot(p[i], u)), e = std::max(e, dot(p[i], u));
      const int b0 = std::clamp(static_cast<int>((a - t0) / pr.bin), 0, bins - 1);
      const int b1 = std::clamp(static_cast<int>((e - t0) / pr.bin), 0, bins - 1);
      for (int b = b0; b <= b1; ++b) sol[b] += strip_area(p.p, static_cast<std::size_t>(p.n), u, t0 + b * pr.bin, t0 + (b + 1) * pr.bin);
    }
    for (int b = 0; b < bins; ++b) {
      pr.at.push_back(t0 + (b + 0.5) * pr.bin);
      pr.fraction.push_back(dom[b] > 0 ? sol[b] / dom[b] : 0);
      pr.wall.push_back(t0 + b * pr.bin < t0 + 2 * mean_r || t0 + (b + 1) * pr.bin > t1 - 2 * mean_r);
    }
    s.profiles.push_back(pr);
  }
  for (std::size_t c = m.particles; c < m.cells(); ++c) s.void_diameters.push_back(std::sqrt(4 * m.area[c] / M_PI));
  std::sort(s.void_diameters.begin(), s.void_diameters.end());
  return s;
}

std::string Packing_stats::to_json() const {
  nlohmann::ordered_json j;
  j["particles"] = particles;
  j["size"] = {{"d10", size.d10}, {"d50", size.d50}, {"d90", size.d90}, {"d10_area", size.d10_area},
               {"d50_area", size.d50_area}, {"d90_area", size.d90_area},
               {"ks_number", size.ks_number < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(size.ks_number)},
               {"ks_area", size.ks_area < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(size.ks_area)},
               {"unit", "circumradius about the area centroid"}};
  j["orientation"] = {{"rose_10deg", rose},
                      {"fabric", {{fabric[0][0], fabric[0][1]}, {fabric[1][0], fabric[1][1]}}},
                      {"fabric_eigenvalues", {fabric_eig[0], fabric_eig[1]}},
                      {"fabric_anisotropy", fabric_anisotropy},
                      {"fabric_major_angle_deg", fabric_angle_deg}};
  j["coordination"] = {{"mean", coordination_mean}, {"histogram", coordination_histogram}, {"rattlers", rattlers}};
  nlohmann::ordered_json pj = nlohmann::ordered_json::array();
  for (const auto& p : profiles) {
    std::vector<int> wall(p.wall.begin(), p.wall.end());
    double inner = 0, cnt = 0;
    for (std::size_t i = 0; i < p.at.size(); ++i)
      if (!p.wall[i]) inner += p.fraction[i], cnt += 1;
    pj.push_back({{"axis", p.axis}, {"bin", p.bin}, {"at", p.at}, {"solid_fraction", p.fraction}, {"wall", wall},
                  {"mean_solid_fraction_away_from_walls", cnt > 0 ? inner / cnt : 0}});
  }
  j["porosity_profiles"] = pj;
  if (!void_diameters.empty())
    j["voids"] = {{"count", void_diameters.size()}, {"median_equivalent_diameter", void_diameters[void_diameters.size() / 2]},
                  {"max_equivalent_diameter", void_diameters.back()}};
  nlohmann::ordered_json sj = nlohmann::ordered_json::array();
  for (const auto& r : shapes)
    sj.push_back({{"name", r.name}, {"count", r.count}, {"requested_number", r.requested_number},
                  {"achieved_number", r.achieved_number}, {"requested_area", r.requested_area},
                  {"achieved_area", r.achieved_area}});
  j["shapes"] = sj;
  return j.dump();
}

std::string psd_svg(const Packing_stats& s) {
  Plot p;
  p.title = "Size distribution (CDF)";
  p.xlabel = "size (circumradius)";
  p.ylabel = "fraction below";
  p.y_min = 0, p.y_max = 1;
  p.series.push_back({"achieved, by number", s.size.cdf_x, s.size.achieved_number, false, 0, ""});
  p.series.push_back({"achieved, by area", s.size.cdf_x, s.size.achieved_area, false, 0, ""});
  if (!s.size.requested_number.empty()) {
    p.series.push_back({"requested, by number", s.size.cdf_x, s.size.requested_number, false, 0, "#9ab6d3"});
    p.series.push_back({"requested, by area", s.size.cdf_x, s.size.requested_area, false, 0, "#f0abac"});
  }
  return plot_svg(p);
}

std::string rose_plot_svg(const Packing_stats& s) { return rose_svg("Principal-axis orientations (10 degree sectors)", s.rose); }

std::string coordination_svg(const Packing_stats& s) {
  Plot p;
  p.title = "Coordination number (mean " + std::to_string(s.coordination_mean).substr(0, 4) + ")";
  p.xlabel = "contacts per particle (boundary included)";
  p.ylabel = "particles";
  Plot_series b{"particles", {}, {}, true, 1, ""};
  for (std::size_t k = 0; k < s.coordination_histogram.size(); ++k) b.x.push_back(static_cast<double>(k)), b.y.push_back(static_cast<double>(s.coordination_histogram[k]));
  p.series.push_back(b);
  return plot_svg(p);
}

std::string porosity_svg(const Packing_stats& s) {
  Plot p;
  p.title = "Solid fraction profiles";
  p.xlabel = "position along the axis (bin centre)";
  p.ylabel = "solid fraction";
  p.y_min = 0, p.y_max = 1;
  for (const auto& pr : s.profiles) p.series.push_back({"along " + pr.axis, pr.at, pr.fraction, false, 0, ""});
  return plot_svg(p);
}

std::string voids_svg(const Packing_stats& s) {
  Plot p;
  p.title = "Void sizes";
  p.xlabel = "equivalent diameter";
  p.ylabel = "voids";
  p.log_x = true;
  Plot_series b{"voids", {}, {}, true, 0, ""};
  if (!s.void_diameters.empty()) {
    const double lo = std::log10(std::max(s.void_diameters.front(), 1e-300)), hi = std::log10(s.void_diameters.back());
    const int bins = 24;
    const double w = std::max(hi - lo, 1e-9) / bins;
    std::vector<double> cnt(bins, 0);
    for (double v : s.void_diameters) cnt[std::clamp(static_cast<int>((std::log10(std::max(v, 1e-300)) - lo) / w), 0, bins - 1)] += 1;
    for (int k = 0; k < bins; ++k) b.x.push_back(std::pow(10.0, lo + (k + 0.5) * w)), b.y.push_back(cnt[k]);
    b.bar_width = w;  // decades, on the log axis
  }
  p.series.push_back(b);
  return plot_svg(p);
}

}  // namespace afpack
