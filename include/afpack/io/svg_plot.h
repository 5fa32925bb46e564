// A small SVG plotting module for the statistics plots (one per file): axes with nice
// ticks, labels, a legend, line and bar series, and a polar histogram. Pure text, no
// dependencies; every plot goes through it.
#pragma once
#include <string>
#include <vector>

namespace afpack {

struct Plot_series {
  std::string label;
  std::vector<double> x, y;  ///< lines: points; bars: bar centres and heights
  bool bars = false;
  double bar_width = 0;      ///< bars: in x units, or decades on a log axis (0: from the spacing of x)
  std::string colour;        ///< empty: from the palette
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Plot_series> series;
  bool log_x = false;
  /// Axis ranges; NaN = from the data.
  double x_min, x_max, y_min, y_max;
  Plot();
};

/// The plot as an SVG document (640 x 420).
std::string plot_svg(const Plot& p);

/// "Nice" tick values covering [lo, hi] (about `target` of them): 1, 2, 5 x 10^k steps.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Viridis colour (5 stops, linear between) for t in [0, 1], as "#rrggbb".
std::string viridis(double t);

/// A rose: a polar histogram over [0, 180) degrees, mirrored to [180, 360), `counts`
/// per equal sector.
std::string rose_svg(const std::string& title, const std::vector<double>& counts);

}  // namespace afpack
