// The navigation field's grid box (scenario/field_box.h).
#include "scenario/field_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenario/geometry.h"

namespace polywall {

FieldBox field_box(const Scenario& sc) {
  const GuidanceDef& g = sc.control.guidance;
  FieldBox box;
  if (sc.obstacles.empty()) return box;
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const Obstacle& o : sc.obstacles) {
    const ObstacleBounds b = obstacle_bounds(o);
    xlo = std::min(xlo, b.lo.x());
    xhi = std::max(xhi, b.hi.x());
    ylo = std::min(ylo, b.lo.y());
    yhi = std::max(yhi, b.hi.y());
  }
  // The swarm's rows, so that every robot that meets the obstacles meets them inside the grid.
  ylo = std::min(ylo, sc.swarm.bottom_y);
  yhi = std::max(yhi, sc.swarm.bottom_y + (sc.swarm.rows - 1) * sc.swarm.spacing);
  box.x0 = xlo - g.upstream;
  box.y0 = ylo - g.side;
  box.nx = std::ceil((xhi + g.downstream - box.x0) / g.spacing) + 1;
  box.ny = std::ceil((yhi + g.side - box.y0) / g.spacing) + 1;
  return box;
}

}  // namespace polywall
