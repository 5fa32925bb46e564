// Refinement of the medium for the effects' solvers. A conforming nodal method on one
// element per cell lets the two void cells at a point contact exchange flux through the
// shared vertex as if they were connected; that artefact does not shrink with the
// particle size, only with elements smaller than the cells. The refinement triangulates
// every cell without new points (one constrained Delaunay triangulation of the whole
// mesh, CGAL) and splits every triangle into four at its edge midpoints, `levels` times.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "afpack/mesh/mesh.h"

namespace afpack {

struct Refined_mesh {
  /// Triangles as cells (CCW); the original points first, in order; boundary rings with
  /// their midpoints; kind and area per triangle. `particles`/`voids` are 0: cells are
  /// not one per particle or void, `parent` says whose they are.
  Mesh mesh;
  std::vector<std::uint32_t> parent;  ///< per triangle: the original cell
};

/// Throws Input_error when the mesh is not conforming (an edge crossed or split by a
/// point) or a cell's triangles do not add up to its area.
Refined_mesh refine_mesh(const Mesh& m, int levels);

/// A constrained Delaunay triangulation of cell c on its own vertices: triangles (CCW) as
/// indices into the cell's vertex list. Throws Input_error if the cell is not a simple
/// polygon its edges close.
std::vector<std::array<int, 3>> cell_triangles(const Mesh& m, std::size_t c);

/// Triangles refine_mesh(m, levels) makes: sum over cells of (vertices - 2) * 4^levels.
double refined_triangles(const Mesh& m, int levels);

}  // namespace afpack
