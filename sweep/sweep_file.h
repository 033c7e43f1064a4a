// The sweep file: which scenario variants to run, parsed and checked once at the boundary. Every error
// names the file, the JSON path and what was expected (an input error, exit 2).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/study.h"

namespace polywall::sweep {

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
