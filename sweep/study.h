// A sweep's study, as the sweep file gives it once read and checked (sweep/sweep_file.h): its method or
// contenders, its base scenario and its axes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sweep/axes.h"

namespace polywall::sweep {

// A contender of a study's base scenario (docs/scenarios.md, "Contenders"), as a sweep runs it: the base
// written as that contender alone, its patch merged over `control` and no `contenders`.
struct StudyContender {
  std::string name;  // as the base names it (a method's name when the base names no contenders)
  Method method = Method::polygon_wall;
  nlohmann::json scenario;  // the base (overrides applied) as this contender alone
};

// The name of the axis that varies the contender (docs/sweeps.md, "Contenders").
inline constexpr const char* kContenderAxis = "contender";

struct Study {
  std::string name;  // sim/names.h's rule, unique in the sweep
  // The study's method: the one it gives, or that of its contender; with a contender axis, that of the
  // axis's first contender (the runs' own methods follow from their contenders).
  Method method = Method::polygon_wall;
  std::string contender;  // the contender the study names, "" for a study of a method or a contender axis
  // The contenders its runs take: the one it names, or one per value of its contender axis in the axis's
  // order; empty for a study of a method.
  std::vector<StudyContender> contenders;
  int contender_axis = -1;  // the index in `axes` of the contender axis, or -1
  std::string base_file;    // absolute path of the study's scenario file
  nlohmann::json base;      // that scenario's JSON with the sweep's overrides applied
  std::string scenario;     // the base scenario's name (its "name", or the file's stem)
  std::vector<Axis> axes;   // the first varies slowest
};

}  // namespace polywall::sweep
