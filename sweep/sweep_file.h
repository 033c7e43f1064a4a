// The sweep file: which scenario variants to run, parsed and checked once at the boundary. Every error
// names the file, the JSON path and what was expected (an input error, exit 2).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "sweep/axes.h"

namespace polywall::sweep {

struct Study {
  std::string name;  // [A-Za-z0-9._-]+, unique in the sweep
  Method method = Method::polygon_wall;
  std::string base_file;   // absolute path of the study's scenario file
  nlohmann::json base;     // that scenario's JSON with the sweep's overrides applied
  std::string scenario;    // the base scenario's name (its "name", or the file's stem)
  std::vector<Axis> axes;  // the first varies slowest
};

struct SweepDef {
  std::string name;  // [A-Za-z0-9._-]+: names the default folder out/sweeps/<name>
  std::string description;
  std::string file;  // absolute path of the sweep file
  std::vector<Study> studies;
};

// Reads and checks a sweep file and the scenario files it names. Throws ScenarioError.
SweepDef load_sweep(const std::string& path);

// True for a name that is safe as a folder name, a CSV cell and a Slurm job name unquoted.
bool is_plain_name(const std::string& name);

}  // namespace polywall::sweep
