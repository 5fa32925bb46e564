// The three run-time accuracy modes and the CGAL kernel each one instantiates.
// This header names the kernels only; CGAL itself is included by kernels.h, which
// only the per-kernel instantiation units and the tests include.
#pragma once
#include <string>

namespace afpack {

enum class Kernel_mode {
  fast,      ///< CGAL::Simple_cartesian<double>, hand-written GJK for overlaps
  filtered,  ///< CGAL::Exact_predicates_inexact_constructions_kernel (Epick)
  exact      ///< CGAL::Exact_predicates_exact_constructions_kernel (Epeck)
};

const char* to_string(Kernel_mode m);
/// Throws Input_error naming `field` for an unknown name.
Kernel_mode parse_kernel_mode(const std::string& s, const std::string& field);

}  // namespace afpack
