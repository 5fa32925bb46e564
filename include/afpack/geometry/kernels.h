// The three CGAL kernels afpack instantiates (see kernel_mode.h). Heavy: include only
// in instantiation units and tests.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

namespace afpack {
using Fast_kernel = CGAL::Simple_cartesian<double>;
using Filtered_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
}  // namespace afpack
