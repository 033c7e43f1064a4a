#include "report/colour_map.h"

#include "render/colour_map.h"

namespace polywall::report {

Rgb viridis(double t) {
  const std::array<double, 3> c = render::viridis_rgb(t);
  return {c[0], c[1], c[2]};
}

}  // namespace polywall::report
