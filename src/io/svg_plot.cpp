#include "afpack/io/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace afpack {

namespace {

const char* palette[] = {"#4e79a7", "#e15759", "#59a14f", "#f28e2b", "#b07aa1", "#76b7b2"};
constexpr double W = 640, H = 420, L = 70, R = 20, T = 40, B = 55;  // size and margins

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

}  // namespace

Plot::Plot()
    : x_min(std::numeric_limits<double>::quiet_NaN()), x_max(x_min), y_min(x_min), y_max(x_min) {}

std::string viridis(double t) {
  static const double st[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char c[16];
  std::snprintf(c, sizeof c, "#%02x%02x%02x", static_cast<int>(st[i][0] + f * (st[i + 1][0] - st[i][0])),
                static_cast<int>(st[i][1] + f * (st[i + 1][1] - st[i][1])), static_cast<int>(st[i][2] + f * (st[i + 1][2] - st[i][2])));
  return c;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target - 1), mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag, step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return t;
}

std::string plot_svg(const Plot& p) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = 0, y1 = -x0;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double hw = s.bars ? 0.5 * (s.bar_width > 0 ? s.bar_width : (s.x.size() > 1 ? s.x[1] - s.x[0] : 1)) : 0;
      const double xa = p.log_x ? std::log10(std::max(s.x[i], 1e-300)) : s.x[i];
      x0 = std::min(x0, xa - hw), x1 = std::max(x1, xa + hw);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!std::isnan(p.x_min)) x0 = p.log_x ? std::log10(p.x_min) : p.x_min;
  if (!std::isnan(p.x_max)) x1 = p.log_x ? std::log10(p.x_max) : p.x_max;
  if (!std::isnan(p.y_min)) y0 = p.y_min;
  if (!std::isnan(p.y_max)) y1 = p.y_max;
  if (!(x1 > x0)) x0 -= 0.5, x1 += 0.5;
  if (!(y1 > y0)) y1 = y0 + 1;
  auto X = [&](double v) { return L + (W - L - R) * ((p.log_x ? std::log10(std::max(v, 1e-300)) : v) - x0) / (x1 - x0); };
  auto Xa = [&](double a) { return L + (W - L - R) * (a - x0) / (x1 - x0); };  // axis units
  auto Y = [&](double v) { return H - B - (H - T - B) * (v - y0) / (y1 - y0); };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text class=\"title\" x=\"" + num(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + esc(p.title) + "</text>\n";
  // Axes, ticks, grid.
  s += "<g class=\"axes\" stroke=\"#333\">\n<line x1=\"" + num(L) + "\" y1=\"" + num(H - B) + "\" x2=\"" + num(W - R) + "\" y2=\"" +
       num(H - B) + "\"/>\n<line x1=\"" + num(L) + "\" y1=\"" + num(T) + "\" x2=\"" + num(L) + "\" y2=\"" + num(H - B) + "\"/>\n</g>\n";
  for (double t : nice_ticks(x0, x1)) {
    const double v = p.log_x ? std::pow(10.0, t) : t;
    if (p.log_x && std::abs(t - std::round(t)) > 1e-9) continue;
    s += "<g class=\"xtick\"><line x1=\"" + num(Xa(t)) + "\" y1=\"" + num(H - B) + "\" x2=\"" + num(Xa(t)) + "\" y2=\"" +
         num(H - B + 5) + "\" stroke=\"#333\"/><text x=\"" + num(Xa(t)) + "\" y=\"" + num(H - B + 18) +
         "\" text-anchor=\"middle\">" + num(v) + "</text></g>\n";
  }
  for (double t : nice_ticks(y0, y1)) {
    s += "<g class=\"ytick\"><line x1=\"" + num(L - 5) + "\" y1=\"" + num(Y(t)) + "\" x2=\"" + num(W - R) + "\" y2=\"" +
         num(Y(t)) + "\" stroke=\"#ddd\"/><text x=\"" + num(L - 8) + "\" y=\"" + num(Y(t) + 4) +
         "\" text-anchor=\"end\">" + num(t) + "</text></g>\n";
  }
  s += "<text x=\"" + num((L + W - R) / 2) + "\" y=\"" + num(H - 12) + "\" text-anchor=\"middle\">" + esc(p.xlabel) + "</text>\n";
  s += "<text x=\"16\" y=\"" + num((T + H - B) / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
       num((T + H - B) / 2) + ")\">" + esc(p.ylabel) + "</text>\n";
  // Series.
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Plot_series& ser = p.series[k];
    const std::string col = ser.colour.empty() ? palette[k % 6] : ser.colour;
    if (ser.bars) {
      const double bw = ser.bar_width > 0 ? ser.bar_width : (ser.x.size() > 1 ? ser.x[1] - ser.x[0] : 1);
      for (std::size_t i = 0; i < ser.x.size(); ++i) {
        const double xa = p.log_x ? X(ser.x[i] * std::pow(10.0, -0.4 * bw)) : X(ser.x[i] - 0.4 * bw);
        const double xb = p.log_x ? X(ser.x[i] * std::pow(10.0, 0.4 * bw)) : X(ser.x[i] + 0.4 * bw);
        s += "<rect class=\"mark\" x=\"" + num(std::min(xa, xb)) + "\" y=\"" + num(std::min(Y(ser.y[i]), Y(0))) +
             "\" width=\"" + num(std::abs(xb - xa)) + "\" height=\"" + num(std::abs(Y(0) - Y(ser.y[i]))) + "\" fill=\"" + col +
             "\" fill-opacity=\"0.8\"/>\n";
      }
    } else {
      s += "<polyline class=\"mark\" fill=\"none\" stroke=\"" + col + "\" stroke-width=\"2\" points=\"";
      for (std::size_t i = 0; i < ser.x.size(); ++i) s += num(X(ser.x[i])) + "," + num(Y(ser.y[i])) + " ";
      s += "\"/>\n";
    }
    // Legend entry.
    const double ly = T + 8 + 18 * static_cast<double>(k);
    s += "<g class=\"legend\"><rect x=\"" + num(W - R - 170) + "\" y=\"" + num(ly - 9) + "\" width=\"12\" height=\"12\" fill=\"" +
         col + "\"/><text x=\"" + num(W - R - 152) + "\" y=\"" + num(ly + 1) + "\">" + esc(ser.label) + "</text></g>\n";
  }
  return s + "</svg>\n";
}

std::string rose_svg(const std::string& title, const std::vector<double>& counts) {
  const double cx = 220, cy = 230, rmax = 170;
  double m = 0;
  for (double c : counts) m = std::max(m, c);
  if (!(m > 0)) m = 1;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"440\" height=\"440\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text class=\"title\" x=\"220\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" + esc(title) + "</text>\n";
  for (int k = 1; k <= 4; ++k)
    s += "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(rmax * k / 4) + "\" fill=\"none\" stroke=\"#ddd\"/>\n";
  for (int a = 0; a < 360; a += 30) {
    const double t = a * M_PI / 180;
    s += "<text x=\"" + num(cx + (rmax + 14) * std::cos(t)) + "\" y=\"" + num(cy - (rmax + 14) * std::sin(t) + 4) +
         "\" text-anchor=\"middle\">" + std::to_string(a) + "</text>\n";
  }
  const std::size_t n = counts.size();
  for (int mirror = 0; mirror < 2; ++mirror)
    for (std::size_t i = 0; i < n; ++i) {
      const double a0 = (180.0 * i / n + 180.0 * mirror) * M_PI / 180, a1 = (180.0 * (i + 1) / n + 180.0 * mirror) * M_PI / 180;
      const double r = rmax * counts[i] / m;
      s += "<path class=\"mark\" fill=\"#4e79a7\" fill-opacity=\"0.8\" stroke=\"white\" d=\"M" + num(cx) + "," + num(cy) + " L" +
           num(cx + r * std::cos(a0)) + "," + num(cy - r * std::sin(a0)) + " A" + num(r) + "," + num(r) + " 0 0 0 " +
           num(cx + r * std::cos(a1)) + "," + num(cy - r * std::sin(a1)) + " Z\"/>\n";
    }
  return s + "</svg>\n";
}

}  // namespace afpack
