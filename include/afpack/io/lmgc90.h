// LMGC90 2D input: the particles as rigid bodies (RBDY2) with one POLYG contactor each,
// in the fixed-column text format of LMGC90's DATBOX/BODIES.DAT.
//
// The columns are those LMGC90 reads (src/Core/rigid_2D/mod_a_BDARY_POLYG.f90,
// read_BDARY_POLYG; mod_RBDY2.f90, read_bodies/write_bodies): keywords in columns 2-6, the
// POLYG vertex count in 40-46 (I7), reals in 14-column fields at 35-48, 56-69 and 77-90
// (read with D14.7). As LMGC90's own writer does, the node is the area centroid and the
// vertices are relative to it, counter-clockwise; avrd = sqrt(area/pi) and gyrd is the
// gyration radius about the centroid (LMGC90's compute_inertia_).
#pragma once
#include <string>
#include <vector>

#include "afpack/core/vec2.h"
#include "afpack/io/outputs.h"
#include "afpack/mesh/mesh.h"

namespace afpack {

/// BODIES.DAT text. `shape[i]` picks the contactor colour of body i (BLUEx, REDxx, GREEN,
/// ... in turn); the bulk behaviour is PLEXx, the name LMGC90's examples use for rigid plexiglass.
std::string lmgc90_bodies(const Polygon_list& particles, const std::vector<int>& shape);
/// The same, streamed: particle i is verts[first[i] .. first[i + 1]), shape[i] its shape.
template <class Shape>
void write_lmgc90_bodies(const std::vector<Vec2>& verts, const std::vector<std::uint32_t>& first, const Shape& shape,
                         Text_sink& out);

/// A real in the 14 columns of a D14.7 field: whichever of the fixed-point form with the
/// most decimals that fits and LMGC90's 0.dddddddD+ee form reads back closer to v (D14.7
/// keeps only 7 digits, too few for touching particles).
std::string lmgc90_real(double v);

/// One body read back from BODIES.DAT, by the columns LMGC90 reads.
struct Lmgc90_body {
  int number = 0;
  std::string behav, color;
  double avrd = 0, gyrd = 0;
  Vec2 node;                  ///< coo1, coo2 of the NO3xx node
  double rotation = 0;        ///< coo3
  std::vector<Vec2> vertices;  ///< as written (relative to the node)
};
/// Parses BODIES.DAT; errors name `source`, the line and what is wrong.
std::vector<Lmgc90_body> read_lmgc90_bodies(const std::string& text, const std::string& source);

}  // namespace afpack
