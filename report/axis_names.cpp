#include "report/axis_names.h"

#include <string_view>

#include "report/sweep_summary.h"

namespace polywall::report {
namespace {

// The methods' parameters (docs/model.md, eqs. 25 and 26) and their units. Positions are in the scenario's
// length units and a step moves a robot by its input (p[k+1] = p[k] + u, alpha a plain gain), so eq. 26's
// k_w (H - s) is a length a step: k_w is 1/step; eq. 25's alpha V / a is one too: k_o is length² a step;
// its sigma = (k_sigma R / r) delta is a length for an angle delta: k_sigma is length per radian.
struct ParameterUnit {
  std::string_view path, unit;
};
constexpr ParameterUnit kUnits[] = {
    {"methods.polygon_wall.k_w", "1/step"},
    {"methods.polygon_wall.H", "length units"},
    {"methods.potential.k_o", "length units²/step"},
    {"methods.potential.sigma_o", "length units"},
    {"methods.potential.k_sigma", "length units/rad"},
    {"methods.potential.k_theta", "1/rad"},
    {"methods.potential.theta_s", "rad"},
};

}  // namespace

std::string axis_label(const std::string& path) {
  for (const ParameterUnit& p : kUnits)
    if (p.path == path) return axis_symbol(path) + " (" + std::string(p.unit) + ")";
  return path;
}

}  // namespace polywall::report
