// The safety filter's quadratic program in two unknowns (docs/model.md, "Extension: a safety filter", "Why it
// holds"): u = argmin |u - v|^2 subject to a_k . u >= b_k, solved exactly over a working set of rows, each
// set by adding its rows one by one as RVO2's linearProgram2 does for its velocity obstacles.
#pragma once

namespace polywall {

// One row, a . u >= b.
struct HalfPlane {
  double ax = 0, ay = 0, b = 0;
};

// Two rows whose lines' directions differ by less than this (relative cross product) are parallel: the
// earlier one bounds the whole of the later one's line or none of it. Dividing by a cross product this
// small would give an arbitrary bound (docs/model.md: a prototype's robots stopped for no reason from it).
inline constexpr double kParallelTolerance = 1e-12;

// A row's line is within this (relative to the sizes of b and a . x) of a parallel row's edge: rounding,
// not a gap, so the row bounds the whole line. The same slack decides that two bounds on one line meet.
inline constexpr double kRoundingSlack = 1e-12;

// The rows a solve starts from and the rows its answer lies on: indices, ascending. An answer lies on two
// rows at most; a set that grows past this holds rows that only rounding keeps finding.
inline constexpr int kWorkingRows = 8;
struct WorkingSet {
  int size = 0;
  int rows[kWorkingRows] = {};
};

// Writes the minimiser to (ux, uy). Returns false when rounding alone leaves no point (the rows' own
// feasible set is never empty in the filter: u = 0 holds every row); (ux, uy) is then unspecified and the
// caller uses u = 0.
// It solves exactly over the working set, adds the row the answer breaks most, and repeats until the answer
// breaks no row (sim/safety_solver.cpp says why that is exact, whatever the set starts with). Over the set
// the rows are added one by one, in their order: where the current point breaks row k, the new optimum lies
// on row k's line, at the clamp of v's projection to the interval the earlier rows leave; the point itself
// is computed from the row or the two rows that fix it (2 x 2 determinants with a fused multiply-add, so a
// vertex of nearly parallel rows keeps its digits).
// `set` holds the rows to start from (the rows a robot's answer lay on the step before: it usually lies on
// them again) and receives the rows this answer lies on; empty when it fell back to every row in order.
bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy,
                        WorkingSet& set);

// The same from an empty set.
bool solve_two_variable(const HalfPlane* rows, int count, double vx, double vy, double& ux, double& uy);

}  // namespace polywall
