// Mesh exports (formats in README.md, "Outputs"): ParaView's VTK XML unstructured grid,
// OFF, Veamy's mesh text, Torres et al.'s text export, and the contact list for DEM codes.
#pragma once
#include <string>

#include "afpack/mesh/mesh.h"

namespace afpack {

/// VTK_POLYGON cells with cell data kind (0 particle, 1 void), id and area, plus the
/// effects' fields (point scalars, cell vectors) if given.
std::string mesh_vtu(const Mesh& m, const Mesh_fields* fields = nullptr);
/// OFF: every cell as a face (z = 0).
std::string mesh_off(const Mesh& m);
/// Veamy: point count, "x y" lines, cell count, "nv i1 ... inv" lines (1-based, CCW).
/// `close_points` receives the number of point pairs closer than 1e-5, which Veamy
/// would merge silently.
std::string mesh_veamy(const Mesh& m, long* close_points = nullptr);
/// Torres et al.: "nPoints nEdges nProps nPolygons nSpaces nBorderPts nBorderSegs",
/// then points, edges, property names, polygons and spaces (index lists, then area),
/// border points and border segments; indices 0-based.
std::string mesh_torres(const Mesh& m);
/// SVG of the cells: particles blue, voids orange, the boundary black; empty above
/// max_cells.
std::string mesh_svg(const Mesh& m, std::size_t max_cells = 400000);
/// The particles alone for ParaView: VTK_POLYGON cells with cell data id, shape (index),
/// size, angle (principal axis, degrees) and coordination.
std::string particles_vtu(const Polygon_list& ps, const std::vector<int>& shape, const std::vector<double>& size,
                          const std::vector<double>& angle_deg, const std::vector<int>& coordination);
/// i,j,type,ax,ay,bx,by,nx,ny,gap,welded (j = -1: the boundary).
std::string contacts_csv(const Mesh& m);

}  // namespace afpack
