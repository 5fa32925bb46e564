#include "afpack/packing/grid.h"

#include <algorithm>
#include <cmath>

namespace afpack {

// Extents that overflow (coordinates near 1e308 in a hostile particle file: the fuzzer
// found the cast of inf cells to int) or a non-positive cell side give a single cell.
static bool sane(Vec2 lo, Vec2 hi, double h) {
  return std::isfinite(hi.x - lo.x) && std::isfinite(hi.y - lo.y) && h > 0 && std::isfinite(h);
}

void Cell_index::init(Vec2 lo, Vec2 hi, double h, std::int64_t max_cells) {
  m_lo = lo;
  if (!sane(lo, hi, h)) {
    m_h = HUGE_VAL;
    m_nx = m_ny = 1;
    return;
  }
  const double w = std::max(hi.x - lo.x, h), ht = std::max(hi.y - lo.y, h);
  m_h = h;
  while ((w / m_h + 1) * (ht / m_h + 1) > static_cast<double>(max_cells)) m_h *= 1.5;
  m_nx = static_cast<int>(w / m_h) + 1;
  m_ny = static_cast<int>(ht / m_h) + 1;
}

void Particle_grid::init(Vec2 lo, Vec2 hi, double h, std::int64_t max_cells) {
  m_lo = lo;
  if (!sane(lo, hi, h)) hi = lo, h = HUGE_VAL;  // one cell
  m_h = h;
  const double nx = std::floor(std::max(hi.x - lo.x, h) / h) + 1, ny = std::floor(std::max(hi.y - lo.y, h) / h) + 1;
  // Beyond 2^62 cells the keys would overflow: such a grid is coarsened (never in practice).
  const double cap = 4.0e18;
  const double grow = nx * ny > cap ? std::sqrt(nx * ny / cap) : 1.0;
  m_h = h * grow;
  m_nx = static_cast<std::int64_t>(nx / grow) + 1;
  m_ny = static_cast<std::int64_t>(ny / grow) + 1;
  m_dense = static_cast<double>(m_nx) * static_cast<double>(m_ny) <= static_cast<double>(max_cells);
  m_next.clear();
  m_used = 0;
  if (m_dense) {
    m_head.assign(static_cast<std::size_t>(m_nx * m_ny), -1);
    m_keys.clear();
  } else {
    m_head.assign(1024, -1);
    m_keys.assign(1024, empty_key);
    m_mask = 1023;
  }
}

void Particle_grid::grow() {
  std::vector<std::int64_t> keys;
  std::vector<int> heads;
  keys.swap(m_keys);
  heads.swap(m_head);
  m_keys.assign(2 * keys.size(), empty_key);
  m_head.assign(2 * keys.size(), -1);
  m_mask = m_keys.size() - 1;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k] != empty_key) {
      const std::size_t slot = find(keys[k]);
      m_keys[slot] = keys[k];
      m_head[slot] = heads[k];
    }
}

void Particle_grid::insert(int id, Vec2 c) {
  if (static_cast<int>(m_next.size()) <= id) m_next.resize(id + 1, -1);
  std::size_t k;
  if (m_dense) {
    k = static_cast<std::size_t>(iy(c.y) * m_nx + ix(c.x));
  } else {
    const std::int64_t key = ix(c.x) * m_ny + iy(c.y);
    k = find(key);
    if (m_keys[k] == empty_key) {
      if (2 * (m_used + 1) > m_keys.size()) {
        grow();
        k = find(key);
      }
      m_keys[k] = key;
      ++m_used;
    }
  }
  m_next[id] = m_head[k];
  m_head[k] = id;
}

void Particle_grid::remove(int id, Vec2 c) {
  std::size_t k;
  if (m_dense) {
    k = static_cast<std::size_t>(iy(c.y) * m_nx + ix(c.x));
  } else {
    k = find(ix(c.x) * m_ny + iy(c.y));
    if (m_keys[k] == empty_key) return;
  }
  if (m_head[k] == id) {
    m_head[k] = m_next[id];
  } else {
    int p = m_head[k];
    while (p >= 0 && m_next[p] != id) p = m_next[p];
    if (p < 0) return;
    m_next[p] = m_next[id];
  }
  m_next[id] = -1;
}

void Segment_grid::init(Vec2 lo, Vec2 hi, double h, const std::vector<std::pair<Vec2, Vec2>>& segs) {
  m_index.init(lo, hi, h, 4 << 20);
  const std::size_t nc = static_cast<std::size_t>(m_index.cells());
  std::vector<int> count(nc + 1, 0);
  auto each_cell = [&](const std::pair<Vec2, Vec2>& s, auto&& f) {
    const int x0 = m_index.cx(std::min(s.first.x, s.second.x)), x1 = m_index.cx(std::max(s.first.x, s.second.x));
    const int y0 = m_index.cy(std::min(s.first.y, s.second.y)), y1 = m_index.cy(std::max(s.first.y, s.second.y));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) f(m_index.cell(ix, iy));
  };
  for (const auto& s : segs) each_cell(s, [&](int k) { ++count[k + 1]; });
  for (std::size_t k = 0; k < nc; ++k) count[k + 1] += count[k];
  m_start = count;
  m_items.assign(static_cast<std::size_t>(count[nc]), 0);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (std::size_t i = 0; i < segs.size(); ++i) each_cell(segs[i], [&](int k) { m_items[fill[k]++] = static_cast<int>(i); });
}

}  // namespace afpack
