// The stream of particles to place (Xia Alg. 6 step 1, Eq. 11-12): shape by number
// fraction, size (circumscribed radius) and rotation from their distributions, all
// from one seeded Rng so a scene and seed fix the stream.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "afpack/core/distribution.h"
#include "afpack/core/shape.h"

namespace afpack {

struct Shape_spec {
  std::string name;      ///< written to particles.csv ("regular6", "random_convex", ...)
  Shape ref;             ///< fixed reference shape (unused for random_convex)
  int random_min = 0;    ///< random_convex: vertex count range (0 = fixed shape)
  int random_max = 0;
  double jitter = -1;    ///< regular with jitter (degrees): drawn anew each time (Torres); < 0: off
  double fraction = 1;   ///< number fraction; normalised over all shapes
  bool has_size = false; ///< own size distribution instead of Particle_params::size
  Distribution size;
};

struct Particle_params {
  std::vector<Shape_spec> shapes;
  Distribution size = Distribution::uniform(1.0, 1.2);  ///< circumscribed radius
  Distribution rotation = Distribution::uniform(0, 360);  ///< degrees
};

/// One particle waiting to be placed: its reference shape, size and rotation, and its
/// vertex offsets from the reference point at the current size.
struct Candidate {
  int shape = 0;
  double size = 1, angle_deg = 0;
  Shape ref;                 ///< the reference (copied only for random shapes)
  std::vector<Vec2> offsets; ///< R U (v_ref) for the current size (Eq. 11)
  double radius = 0;         ///< circumscribed radius of offsets
  double trig_angle = NAN, sin_a = 0, cos_a = 1;  ///< sincos of angle_deg, kept by resize
  /// Recomputes offsets for size `s` (same rotation): used by the fits of Alg. 4.
  void resize(double s);
  Poly_view view() const { return {offsets.data(), static_cast<int>(offsets.size())}; }
};

/// The smallest circumradius any draw can have (the smallest size of a shape that is
/// drawn at all): an empty disc this large holds a particle in any orientation.
double smallest_circumradius(const Particle_params& p);
/// The smallest inscribed radius about the reference point over the fixed shapes at their
/// smallest size (random shapes are skipped; +inf if all are random); for messages.
double smallest_inradius(const Particle_params& p);

class Particle_source {
 public:
  Particle_source(const Particle_params& p, std::uint64_t seed);
  void next(Candidate& c);
  /// Largest size any shape can draw.
  double max_radius() const;

 private:
  const Particle_params& m_params;
  Rng m_rng;
  std::vector<double> m_cdf;
};

}  // namespace afpack
