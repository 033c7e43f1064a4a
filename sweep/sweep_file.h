// The sweep file: which scenario variants to run, parsed and checked once at the boundary. Every error
// names the file, the JSON path and what was expected (an input error, exit 2).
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

// The contender run with the axis `values` of a study (the study's own, or its contender axis's value),
// or nullptr for a study of a method.
const StudyContender* run_contender(const Study& study, const std::vector<nlohmann::json>& values);
// The method of that run: its contender's, else the study's.
Method run_method(const Study& study, const std::vector<nlohmann::json>& values);
// The contender name of that run for tables and records, "" for a study of a method.
std::string run_contender_name(const Study& study, const std::vector<nlohmann::json>& values);

struct SweepDef {
  std::string name;  // sim/names.h's rule: names the default folder out/sweeps/<name>
  std::string description;
  std::string file;  // absolute path of the sweep file
  std::vector<Study> studies;
};

// The most runs a sweep may plan unless told otherwise (--max-runs): a sweep file from someone else must
// not take a login node down. A million-run plan takes tens of MB and tens of seconds; ten million, ten
// times.
constexpr long long kDefaultMaxRuns = 10'000'000;
// The most --max-runs may allow: plan indices are ints.
constexpr long long kMaxRunsCeiling = 1'000'000'000;

// Reads and checks a sweep file and the scenario files it names. Throws ScenarioError. The number of
// runs (the sum over studies of the product of their axes' lengths) is counted first, from the file's
// text alone, and a sweep of more than `max_runs` is refused before any axis is expanded.
SweepDef load_sweep(const std::string& path, long long max_runs = kDefaultMaxRuns);

}  // namespace polywall::sweep
