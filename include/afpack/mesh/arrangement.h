// The mesh as a CGAL Arrangement_2 with tagged faces (particle k, void j, outside),
// for the arrangement.txt export and as the test oracle of the mesh. The kernel is
// Epick: the welded edges meet only at their end points (the mesh's exact check), so
// insert_non_intersecting_curves needs predicates only, and Epick's are exact on the
// stored doubles; written with 17 digits, the text reads back bit for bit
// (CGAL-NOTES). CGAL stays inside src/mesh/arrangement.cpp.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "afpack/mesh/mesh.h"

namespace afpack {

struct Arrangement_summary {
  std::size_t vertices = 0, edges = 0, faces = 0;  ///< faces include the unbounded one
  std::size_t particle_faces = 0, void_faces = 0, outside_faces = 0;
  std::size_t faces_with_holes = 0;                ///< bounded faces with inner CCBs
  /// Per tagged face, indexed like the mesh cells (particles, then voids): its area
  /// from the arrangement's own boundary, or -1 if no face carries that tag.
  std::vector<double> cell_area;
  std::vector<std::pair<double, double>> vertex_xy;  ///< sorted, for round-trip checks
  double build_s = 0, tag_s = 0;
};

/// Builds the arrangement of every mesh edge (cells, boundary, bridges). `sweep` uses
/// CGAL::insert (the general sweep, which also finds intersections) instead of
/// insert_non_intersecting_curves: the baseline of the benchmark. With `text`, writes
/// CGAL's arrangement text format (face data "kind id": 0 particle, 1 void, 2 outside).
Arrangement_summary mesh_arrangement(const Mesh& m, bool sweep, std::string* text = nullptr);

/// Reads arrangement text as written above (Input_error naming `source` if it cannot).
Arrangement_summary read_arrangement(const std::string& text, const std::string& source, std::size_t cells);

}  // namespace afpack
