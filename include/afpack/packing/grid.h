// Uniform spatial grids: particles (linked lists through a per-particle `next`) and
// boundary segments (cell lists). A query visits every item whose cell meets the
// query box, so overlap candidates are complete, not a window of the front.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "afpack/core/vec2.h"

namespace afpack {

class Cell_index {
 public:
  /// Cells of side >= h over [lo, hi]; the side grows if needed to keep at most
  /// max_cells cells (sparse domains then cost more per query, never memory).
  void init(Vec2 lo, Vec2 hi, double h, std::int64_t max_cells);
  int cx(double x) const { return clampi(static_cast<long>(std::floor((x - m_lo.x) / m_h)), m_nx); }
  int cy(double y) const { return clampi(static_cast<long>(std::floor((y - m_lo.y) / m_h)), m_ny); }
  int cell(int ix, int iy) const { return iy * m_nx + ix; }
  std::int64_t cells() const { return static_cast<std::int64_t>(m_nx) * m_ny; }

 private:
  static int clampi(long v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : static_cast<int>(v)); }
  Vec2 m_lo;
  double m_h = 1;
  int m_nx = 1, m_ny = 1;
};

class Particle_grid {
 public:
  void init(Vec2 lo, Vec2 hi, double h, std::int64_t max_cells);
  void insert(int id, Vec2 c);
  /// Calls f(id) for every particle whose centre lies in a cell meeting the box
  /// [c - r, c + r]; r must be >= (query radius + largest particle radius).
  template <class F>
  void query(Vec2 c, double r, F&& f) const {
    const int x0 = m_index.cx(c.x - r), x1 = m_index.cx(c.x + r);
    const int y0 = m_index.cy(c.y - r), y1 = m_index.cy(c.y + r);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        for (int id = m_head[m_index.cell(ix, iy)]; id >= 0; id = m_next[id]) f(id);
  }

 private:
  Cell_index m_index;
  std::vector<int> m_head, m_next;
};

class Segment_grid {
 public:
  /// Segments are binned by their bounding boxes.
  void init(Vec2 lo, Vec2 hi, double h, const std::vector<std::pair<Vec2, Vec2>>& segs);
  /// Calls f(segment index) for each segment binned in a cell meeting [c - r, c + r];
  /// a segment may be reported more than once.
  template <class F>
  void query(Vec2 c, double r, F&& f) const {
    const int x0 = m_index.cx(c.x - r), x1 = m_index.cx(c.x + r);
    const int y0 = m_index.cy(c.y - r), y1 = m_index.cy(c.y + r);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const int k = m_index.cell(ix, iy);
        for (int i = m_start[k]; i < m_start[k + 1]; ++i) f(m_items[i]);
      }
  }

 private:
  Cell_index m_index;
  std::vector<int> m_start, m_items;
};

}  // namespace afpack
