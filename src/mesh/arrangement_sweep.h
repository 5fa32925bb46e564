// The baseline and oracle: CGAL::insert (the general sweep, which computes every
// intersection) on Epeck, whose constructions are exact (with Epick the sweep's
// intersection points are inexact and trip CGAL's assertions; CGAL-NOTES).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "afpack/mesh/arrangement.h"

namespace afpack {

/// Counts only (vertices, edges, faces) and the build time; no tags.
Arrangement_summary mesh_arrangement_sweep(const Mesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges);

}  // namespace afpack
