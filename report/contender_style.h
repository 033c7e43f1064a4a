// How the report names and colours the runs it compares: a scenario's contenders by their names and the
// palette's colours in their order (render/style.h), a scenario without contenders by its methods' names
// and colours, as it always has.
#pragma once

#include <string>
#include <vector>

#include "render/style.h"
#include "report/plot_style.h"
#include "sim/run.h"

namespace polywall::report {

// The palette's colour names, in kContenderPalette's order, for captions.
inline constexpr const char* kContenderColourNames[] = {
    "blue", "vermillion", "bluish green", "reddish purple", "orange", "sky blue", "black"};

// Run `index` of a section's runs, as a plot colour.
inline Rgb run_plot_colour(const Scenario& sc, const RunResult& run, size_t index) {
  if (!sc.named_contenders) return method_colour(run.method);
  const render::Rgba c = render::run_colour(true, run.method, index);
  return {c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

// Whether `runs` are exactly the paper's pair, potential and polygon_wall under their methods' names: a
// section of them keeps the paper's two-method words ("Both methods"). Named contenders, ORCA beside them
// or a single method take the words written for any number.
inline bool paper_pair(const std::vector<const RunResult*>& runs) {
  if (runs.size() != 2 || runs[0]->method == runs[1]->method) return false;
  return paper_method(*runs[0]) && paper_method(*runs[1]);
}

// "polygon_wall blue, pw-safe vermillion, ...": each run with its colour (run_plot_colour's), for a caption.
inline std::string run_colour_words(const Scenario& sc, const std::vector<const RunResult*>& runs) {
  std::string s;
  for (size_t i = 0; i < runs.size(); ++i) {
    const Method m = runs[i]->method;
    const char* colour = sc.named_contenders ? kContenderColourNames[i % std::size(kContenderColourNames)]
                         : m == Method::potential ? "brown"
                         : m == Method::orca      ? "bluish green"
                                                  : "blue";
    s += fmt::format("{}{} {}", i == 0 ? "" : ", ", run_name(*runs[i]), colour);
  }
  return s;
}

// The CSS class of a run's name in tables: its method's colour, or its place's in the palette.
inline std::string run_class(const Scenario& sc, const RunResult& run, size_t index) {
  return sc.named_contenders ? fmt::format("c-{}", index % std::size(render::kContenderPalette))
                             : fmt::format("m-{}", method_name(run.method));
}

}  // namespace polywall::report
