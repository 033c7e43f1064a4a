// Colours and sizes shared by every plot, so the two methods look the same in every figure.
#pragma once

#include "scenario/scenario.h"

namespace polywall::report {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
};

// Okabe & Ito's palette (2008), distinguishable with every common colour-vision deficiency.
namespace okabe_ito {
inline constexpr Rgb black{0, 0, 0};
inline constexpr Rgb orange{0.902, 0.624, 0.0};
inline constexpr Rgb sky_blue{0.337, 0.706, 0.914};
inline constexpr Rgb bluish_green{0.0, 0.620, 0.451};
inline constexpr Rgb yellow{0.941, 0.894, 0.259};
inline constexpr Rgb blue{0.0, 0.447, 0.698};
inline constexpr Rgb vermillion{0.835, 0.369, 0.0};
inline constexpr Rgb reddish_purple{0.800, 0.475, 0.655};
}  // namespace okabe_ito

// One colour per method across all comparison plots (and the HTML's table headers).
inline Rgb method_colour(Method m) {
  return m == Method::potential ? okabe_ito::orange
         : m == Method::orca    ? okabe_ito::bluish_green
                                : okabe_ito::blue;
}

// Neighbour lines of a distance plot, in the order of N_i; yellow is left out, it vanishes on white.
inline constexpr Rgb kNeighbourColours[] = {okabe_ito::orange, okabe_ito::sky_blue, okabe_ito::bluish_green,
                                            okabe_ito::reddish_purple, okabe_ito::vermillion};

// Sizes in CSS pixels; PNGs are drawn at 2x of these.
inline constexpr double kPlotWidth = 640;
inline constexpr double kPlotHeight = 380;
inline constexpr double kFontSize = 12;       // tick labels, legend
inline constexpr double kTitleFontSize = 14;  // plot title
inline constexpr const char* kFontFamily = "DejaVu Sans";

}  // namespace polywall::report
