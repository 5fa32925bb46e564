// Uniform spatial grids: particles (linked lists through a per-particle `next`) and
// boundary segments (cell lists). A query visits every item whose cell meets the
// query box, so overlap candidates are complete, not a window of the front.
#pragma once
#include <algorithm>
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
  int cx(double x) const { return clampd(std::floor((x - m_lo.x) / m_h), m_nx); }
  int cy(double y) const { return clampd(std::floor((y - m_lo.y) / m_h), m_ny); }
  int cell(int ix, int iy) const { return iy * m_nx + ix; }
  std::int64_t cells() const { return static_cast<std::int64_t>(m_nx) * m_ny; }
  int nx() const { return m_nx; }
  int ny() const { return m_ny; }
  double side() const { return m_h; }
  Vec2 centre(int ix, int iy) const { return {m_lo.x + (ix + 0.5) * m_h, m_lo.y + (iy + 0.5) * m_h}; }

 private:
  // Clamped before the conversion: a query box may reach +-inf (UBSan found the cast of
  // -inf to long in a hard case), and NaN goes to cell 0.
  static int clampd(double v, int n) { return !(v >= 0) ? 0 : (v >= n ? n - 1 : static_cast<int>(v)); }
  Vec2 m_lo;
  double m_h = 1;
  int m_nx = 1, m_ny = 1;
};

// Cells of side h (never coarsened). Dense (a head per cell) when the domain's bounding
// box needs at most max_cells cells; otherwise hashed on the occupied cells only, so
// particles that are tiny against the domain still find few neighbours per cell (no
// crowded cells, memory proportional to the particles).
class Particle_grid {
 public:
  void init(Vec2 lo, Vec2 hi, double h, std::int64_t max_cells);
  void insert(int id, Vec2 c);
  /// Takes out particle id, inserted at c; the others keep their order in queries (the
  /// cell stays occupied, so a hashed grid's queries visit the same cells as before).
  void remove(int id, Vec2 c);
  /// Calls f(id) for every particle whose centre lies in a cell meeting the box
  /// [c - r, c + r]; r must be >= (query radius + largest particle radius).
  template <class F>
  void query(Vec2 c, double r, F&& f) const {
    if (m_dense) {
      dense_cells(c, r, [&](std::int64_t k) {
        for (int id = m_head[static_cast<std::size_t>(k)]; id >= 0; id = m_next[id]) f(id);
      });
      return;
    }
    const std::int64_t x0 = ix(c.x - r), x1 = ix(c.x + r), y0 = iy(c.y - r), y1 = iy(c.y + r);
    // A box larger than the occupied cells: scan those instead of the box.
    if (static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1) > static_cast<double>(m_used)) {
      for (std::size_t k = 0; k < m_keys.size(); ++k) {
        if (m_keys[k] == empty_key) continue;
        const std::int64_t x = m_keys[k] / m_ny, y = m_keys[k] % m_ny;
        if (x < x0 || x > x1 || y < y0 || y > y1) continue;
        for (int id = m_head[k]; id >= 0; id = m_next[id]) f(id);
      }
      return;
    }
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) {
        const std::size_t k = find(x * m_ny + y);
        if (m_keys[k] != empty_key)
          for (int id = m_head[k]; id >= 0; id = m_next[id]) f(id);
      }
  }
  bool dense() const { return m_dense; }
  /// Whether query(c, r, ...) visits the cell of point p.
  bool reports(Vec2 p, Vec2 c, double r) const {
    const std::int64_t x = ix(p.x), y = iy(p.y);
    return x >= ix(c.x - r) && x <= ix(c.x + r) && y >= iy(c.y - r) && y <= iy(c.y + r);
  }
  double cell_size() const { return m_h; }
  /// Dense grids: the cells query(c, r, ...) visits, in its order (f(cell index)); within
  /// a cell query() reports the particles newest first.
  template <class F>
  void dense_cells(Vec2 c, double r, F&& f) const {
    const std::int64_t x0 = ix(c.x - r), x1 = ix(c.x + r), y0 = iy(c.y - r), y1 = iy(c.y + r);
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) f(y * m_nx + x);
  }
  /// Dense grids: the cell of point c.
  std::int64_t dense_cell(Vec2 c) const { return iy(c.y) * m_nx + ix(c.x); }
  /// How many cells query(c, r) visits: the box's, or the occupied cells when hashed.
  double box_cells(Vec2 c, double r) const {
    const double box = static_cast<double>(ix(c.x + r) - ix(c.x - r) + 1) * static_cast<double>(iy(c.y + r) - iy(c.y - r) + 1);
    return m_dense ? box : std::min(box, static_cast<double>(m_used));
  }

 private:
  static constexpr std::int64_t empty_key = -1;
  std::int64_t ix(double x) const { return clamp(std::floor((x - m_lo.x) / m_h), m_nx); }
  std::int64_t iy(double y) const { return clamp(std::floor((y - m_lo.y) / m_h), m_ny); }
  static std::int64_t clamp(double v, std::int64_t n) {
    return !(v >= 0) ? 0 : (v >= static_cast<double>(n) ? n - 1 : static_cast<std::int64_t>(v));  // NaN: 0
  }
  std::size_t find(std::int64_t key) const {  // open addressing, linear probing
    std::size_t k = static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> 20) & m_mask;
    while (m_keys[k] != empty_key && m_keys[k] != key) k = (k + 1) & m_mask;
    return k;
  }
  void grow();
  Vec2 m_lo;
  double m_h = 1;
  std::int64_t m_nx = 1, m_ny = 1;
  bool m_dense = true;
  std::vector<int> m_head, m_next;
  std::vector<std::int64_t> m_keys;  // hashed mode: cell key x * ny + y per slot
  std::size_t m_mask = 0, m_used = 0;
};

class Segment_grid {
 public:
  /// Segments are binned by their bounding boxes.
  void init(Vec2 lo, Vec2 hi, double h, const std::vector<std::pair<Vec2, Vec2>>& segs);
  /// The cells meeting the box [c - r, c + r], as column and row ranges.
  struct Cell_box {
    int x0, x1, y0, y1;
    bool operator==(const Cell_box& o) const { return x0 == o.x0 && x1 == o.x1 && y0 == o.y0 && y1 == o.y1; }
  };
  Cell_box cells(Vec2 c, double r) const {
    return {m_index.cx(c.x - r), m_index.cx(c.x + r), m_index.cy(c.y - r), m_index.cy(c.y + r)};
  }
  /// Calls f(segment index) for each segment binned in a cell meeting [c - r, c + r];
  /// a segment may be reported more than once.
  template <class F>
  void query(Vec2 c, double r, F&& f) const {
    query(cells(c, r), f);
  }
  template <class F>
  void query(const Cell_box& b, F&& f) const {
    for (int iy = b.y0; iy <= b.y1; ++iy)
      for (int ix = b.x0; ix <= b.x1; ++ix) {
        const int k = m_index.cell(ix, iy);
        for (int i = m_start[k]; i < m_start[k + 1]; ++i) f(m_items[i]);
      }
  }
  const Cell_index& index() const { return m_index; }
  /// The segments binned in cell k: [begin, end) of indices.
  const int* cell_begin(int k) const { return m_items.data() + m_start[k]; }
  const int* cell_end(int k) const { return m_items.data() + m_start[k + 1]; }

 private:
  Cell_index m_index;
  std::vector<int> m_start, m_items;
};

}  // namespace afpack
