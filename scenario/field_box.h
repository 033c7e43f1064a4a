// The navigation field's grid box (docs/model.md, "Extension: guidance round obstacles"), at the boundary:
// the scenario's check refuses a grid too large to solve before any node is made, and the field's solve
// (sim/navigation_field.h) lays its grid on the same box.
#pragma once

#include "scenario/scenario.h"

namespace polywall {

// The grid's box for `scenario`: the obstacles' bounding box and the swarm's rows, widened by the
// guidance's upstream, downstream and side margins, in whole steps of h. Without obstacles, empty. Its
// node counts are doubles, so that the scenario's check can refuse an absurd grid before it is an int.
struct FieldBox {
  double x0 = 0, y0 = 0;  // the first node
  double nx = 0, ny = 0;  // nodes along x and y (whole numbers)
};
FieldBox field_box(const Scenario& scenario);

}  // namespace polywall
