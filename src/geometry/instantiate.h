// Explicit instantiation of the whole kernel-templated geometry core for one kernel K.
// Each instantiate_<mode>.cpp includes this once, so CGAL is compiled once per kernel.
#pragma once
#include "contact_impl.h"
#include "locus_impl.h"
#include "placement_impl.h"

#define AFPACK_INSTANTIATE_GEOMETRY(K)                                                                     \
  template void minkowski_locus<K>(Poly_view, Poly_view, std::vector<K::Point_2>&);                        \
  template Contact_state polygon_contact<K>(const K::Point_2*, int, const K::Point_2*, int);               \
  template Contact_state polygon_contact<K>(Poly_view, Poly_view);                                         \
  template Wall_state wall_contact<K>(const K::Point_2*, int, Vec2, Vec2);                                 \
  template Wall_state wall_contact<K>(Poly_view, Vec2, Vec2);                                              \
  template std::optional<K::Point_2> place<K>(const Element&, const Element&, Poly_view, Placement_scratch<K>&, \
                                                    const std::function<bool(Vec2)>&); \
  template std::optional<Vec2> place_rounded<K>(const Element&, const Element&, Poly_view, Placement_scratch<K>&, \
                                               const std::function<bool(Vec2)>&); \
  template void locus_intersections<K>(const std::vector<K::Point_2>&, const std::vector<K::Point_2>&,             \
                                       std::vector<K::Point_2>&, const Height_band*);                                         \
  template std::optional<K::Point_2> place_along_ray<K>(const Element&, Poly_view, Vec2, Vec2, Placement_scratch<K>&);
