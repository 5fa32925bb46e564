// Statistics of a packing, from any packing (ours or a file): the size distribution
// achieved against the one requested, orientations, the fabric of contact normals,
// coordination, porosity profiles, void sizes and shapes. Contacts and voids come from
// the mesh (one contact detection for everything).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "afpack/domain/domain.h"
#include "afpack/mesh/mesh.h"
#include "afpack/packing/particle_source.h"

namespace afpack {

struct Size_stats {
  std::vector<double> sizes;                ///< achieved, sorted (circumradius about the area centroid)
  std::vector<double> cdf_x;                ///< grid for the CDFs below
  std::vector<double> requested_number, requested_area;  ///< requested CDFs on cdf_x (empty: none)
  std::vector<double> achieved_number, achieved_area;
  double d10 = 0, d50 = 0, d90 = 0;         ///< by number, achieved
  double d10_area = 0, d50_area = 0, d90_area = 0;
  double ks_number = -1, ks_area = -1;      ///< sup |achieved - requested| (-1: nothing requested)
};

struct Packing_stats {
  std::size_t particles = 0;
  Size_stats size;
  std::vector<double> angle_deg;            ///< principal-axis angle per particle, [0, 180); -1: isotropic
  std::vector<double> size_of;              ///< size per particle (in particle order)
  std::vector<double> rose;                 ///< counts in 18 sectors of 10 degrees (anisotropic particles)
  double fabric[2][2] = {{0, 0}, {0, 0}};   ///< (1/Nc) sum n n^T over particle-particle contacts
  double fabric_eig[2] = {0, 0}, fabric_anisotropy = 0, fabric_angle_deg = 0;
  std::vector<int> coordination;            ///< per particle (boundary contacts included)
  std::vector<long> coordination_histogram;
  double coordination_mean = 0;
  long rattlers = 0;
  struct Profile {
    std::string axis;                       ///< "gravity", "x" or "y"
    double bin = 0;                         ///< bin width (about 2 mean sizes)
    std::vector<double> at, fraction;       ///< bin centre (height along the axis), solid fraction
    std::vector<char> wall;                 ///< bin within one mean size of the domain's extent
  };
  std::vector<Profile> profiles;
  std::vector<double> void_diameters;       ///< equivalent diameters of the voids, sorted
  struct Shape_row {
    std::string name;
    double requested_number = 0, achieved_number = 0, requested_area = 0, achieved_area = 0;
    long count = 0;
  };
  std::vector<Shape_row> shapes;
  std::string to_json() const;
};

/// `requested` may be null (a packing file: nothing requested); `shape` per particle
/// (or null); `sizes` the packer's own sizes (or null: the circumradius about the area
/// centroid, which equals the size for every built-in shape up to rounding).
/// `gravity`: the profile axis "gravity" points against it.
Packing_stats packing_stats(const Domain& d, const Polygon_list& ps, const Mesh& m, const Particle_params* requested,
                            const std::vector<int>* shape, Vec2 gravity, const std::vector<double>* sizes = nullptr);

/// The plots: psd.svg, rose.svg, coordination.svg, porosity.svg, voids.svg.
std::string psd_svg(const Packing_stats& s);
std::string rose_plot_svg(const Packing_stats& s);
std::string coordination_svg(const Packing_stats& s);
std::string porosity_svg(const Packing_stats& s);
std::string voids_svg(const Packing_stats& s);

/// sup |F_n - F| between the empirical CDF of `sorted` and the CDF `F` (evaluated at
/// the sample points from both sides): the Kolmogorov-Smirnov distance.
double ks_distance(const std::vector<double>& sorted, const std::function<double(double)>& F);

}  // namespace afpack
