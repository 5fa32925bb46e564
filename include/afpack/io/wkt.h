// WKT as Shapely, GEOS and QGIS write it: POLYGON and MULTIPOLYGON, 2D only. Our own
// parser (not CGAL's) so that every error names the source, line, column and what was
// expected. Writing uses 17 significant digits, which round-trips every double.
#pragma once
#include <string>
#include <vector>

#include "afpack/domain/domain.h"

namespace afpack {

/// Parses one POLYGON or MULTIPOLYGON (rings closed: last point = first point).
/// The result is not yet validated (call Domain::validate). Throws Input_error.
Domain parse_wkt_domain(const std::string& text, const std::string& source);
/// Parses a particle file: one POLYGON per non-empty line, outer ring only.
std::vector<Ring> parse_wkt_particles(const std::string& text, const std::string& source);

std::string format_double(double v);  ///< shortest decimal that reads back exactly (<= 17 digits)
std::string to_wkt(const Ring& r);     ///< POLYGON((...)) with the ring closed
std::string to_wkt(const Domain& d);   ///< POLYGON or MULTIPOLYGON

}  // namespace afpack
