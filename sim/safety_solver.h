// The safety filter's quadratic program in two unknowns (MODEL.md, "Extension: a safety filter", "Why it
// holds"): u = argmin |u - v|^2 subject to a_k . u >= b_k, solved exactly by adding the rows one by one, as
// RVO2's linearProgram2 does for its velocity obstacles.
#pragma once

namespace polywall {

// One row, a . u >= b.
struct HalfPlane {
  double ax = 0, ay = 0, b = 0;
};

// Two rows whose lines' directions differ by less than this (relative cross product) are parallel: the
// earlier one bounds the whole of the later one's line or none of it. Dividing by a cross product this
// small would give an arbitrary bound (MODEL.md: a prototype's robots stopped for no reason from it).
inline constexpr double kParallelTolerance = 1e-12;

// A row's line is within this (relative to the sizes of b and a . x) of a parallel row's edge: rounding,
// not a gap, so the row bounds the whole line. The same slack decides that two bounds on one line meet.
inline constexpr double kRoundingSlack = 1e-12;

// The rows in order; writes the minimiser to (ux, uy). Returns false when rounding alone leaves no point
// (the rows' own feasible set is never empty in the filter: u = 0 holds every row); (ux, uy) is then
// unspecified and the caller uses u = 0.
// Where the current point breaks row k, the new optimum lies on row k's line, at the clamp of v's
// projection to the interval the earlier rows leave; the point itself is computed from the row or the two
// rows that fix it (2 x 2 determinants with a fused multiply-add, so a vertex of nearly parallel rows
// keeps its digits).
bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy);

}  // namespace polywall
