// The one tick algorithm of polywall: Heckbert's nice numbers ("Nice numbers for graph labels", Graphics
// Gems, 1990). The renderer's axes and scale bar (render/layout.h nice_step) and the report's plots
// (report/plot_ticks.h) both take their steps from it, so a world axis and a plot axis round alike.
#pragma once

namespace polywall::render {

// The nice number near x > 0: 1, 2, 5 or 10 times a power of ten. With `round`, the nearest one
// (f < 1.5 -> 1, < 3 -> 2, < 7 -> 5, else 10 for x = f * 10^e); otherwise the smallest one not below x.
// Not positive or not finite: 1.
double nice_number(double x, bool round);

}  // namespace polywall::render
