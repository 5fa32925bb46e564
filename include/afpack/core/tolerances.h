// Every tolerance of the packer, with its unit and why it has this value.
#pragma once

namespace afpack::tol {

/// Alg. 4 tau_1, relative to the particle size: a boundary fit stops once the gap to
/// the boundary line is in [0, fit_gap * size]. Never negative: the fitted particle is
/// on the non-overlapping side, so exact certification does not undo the fit.
constexpr double fit_gap = 1e-11;
/// Alg. 4 tau_2, relative to lambda: the fit stops when b - a < fit_lambda * lambda.
constexpr double fit_lambda = 1e-14;
/// Alg. 4: the gap d(a) at the bracket's clear end against the bracket's width: a
/// smooth fit changes the gap by about the change of size (slope ~1), so a gap over
/// this many bracket widths is a jump of the placement, which no size in the bracket
/// closes; the fit keeps a (a non-touching size at the jump).
constexpr double fit_jump_slope = 1e3;
/// Alg. 4: steps cap (halving alone needs log2(1/fit_lambda) ~ 47; this bounds the loop).
constexpr int fit_max_steps = 80;
/// Fig. 10B: re-fits against further boundary lines after the first (corners).
constexpr int fit_max_lines = 4;
/// Rounding repair: nudges of 4 ulp * 2^k of the coordinates' magnitude, k < this.
constexpr int repair_max_steps = 24;
/// Fast mode only: every placed particle is moved this far (relative to its coordinate
/// magnitude) away from the two elements it touches, so that double rounding of the
/// touching position rarely makes it overlap them. 64 eps ~ 1.4e-14.
constexpr double fast_slop = 64 * 2.220446049250313e-16;
/// An overlap shallower than this (relative to the particle size) with a particle the
/// candidate was not placed against is a rounding artefact (lattice neighbours meeting
/// at a corner) and is repaired by a nudge, not treated as a blocked position.
constexpr double rounding_depth = 1e-10;
/// Front window (nodes each way) searched for an overlapped particle to apply the
/// Feng-Han-Owen front update (Fig. 9). Overlaps farther away close the segment.
constexpr int front_window = 64;
/// A candidate that closes this many segments in a row is replaced by a fresh draw, so
/// one unplaceable particle cannot close the whole front.
constexpr int candidate_max_failures = 8;
/// In a front of particles of at most 2 * candidate_max_failures segments, a candidate
/// that has closed every segment (the front would die) is redrawn and the loop reopens,
/// at most this
/// many times per front: a few oversized draws cannot kill a young front.
constexpr int small_front_revivals = 64;
/// Completeness pass: searches for room (an empty disc of the smallest circumradius),
/// each followed by new fronts at the room found. Beyond this the report says room is left.
constexpr int max_room_sweeps = 64;
/// Broad phase (Fig. 13): discs are compared with this relative margin so that the
/// rounding of radii and centres can never discard a touching pair.
constexpr double broad_margin = 1e-9;

/// Placement (Alg. 3): loci edges parallel and collinear to within this fraction of
/// their length count as a shared collinear piece (a rounded lattice's degenerate loci);
/// bounding boxes are grown by the same fraction so such edges still meet the box test.
constexpr double collinear_rel = 1e-12;
/// Placement: candidates whose distances to the front line differ by less than this
/// times the front length squared are ties (ranked by distance to ref(d) instead), and
/// one this close on the left still counts as on the line.
constexpr double placement_tie = 1e-9;
/// A boundary-fitted particle "touches" its line when its gap is at most this times its
/// size (reports and the Alg. 4 flag; fits themselves stop at fit_gap).
constexpr double touch_report = 1e-9;

/// Gravity heuristic: the resolution of a source's room floor (lowest_room), relative to
/// the smallest inradius to come. Coarser is cheaper and only lowers the bound.
constexpr double room_floor_resolution = 0.02;
/// Gravity after a discard: the resolution of a pair's highest clearance
/// (highest_clearance), relative to the same inradius. The bound exceeds the clearance
/// by up to 1.5 times it; the jittered pentagons' inradii span 13 %.
constexpr double pair_clearance_resolution = 0.005;

/// Largest coordinate magnitude a domain may have: the double filters' static error
/// bounds need products of coordinates far from overflow (Domain::validate enforces it).
constexpr double max_coordinate = 1e15;

}  // namespace afpack::tol
