// A scenario's `contenders` at the boundary (docs/scenarios.md, "Contenders"): the list's names and
// methods, and each patch merged over the scenario's `control`. scenario_parse.cpp reads each merged
// control with the same reader as the scenario's own, so a contender is checked exactly as a base is.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/json_reader.h"
#include "scenario/scenario.h"

namespace polywall {

// Longest contender name: it heads a table column and a caption, and names a folder.
inline constexpr size_t kMaxContenderName = 40;

// "" when `name` keeps to the rule of contender names, otherwise what is wrong.
std::string contender_name_problem(const std::string& name);

// One entry of `contenders`, its name and method checked, its control not yet read.
struct ContenderEntry {
  std::string name;
  Method method = Method::polygon_wall;
  nlohmann::json control;  // the scenario's `control` with the entry's patch merged over it
  ContenderSource source = ContenderSource::simulated;
  std::string path{};  // "run" or "trajectory" as written
  int save_every = 1;
  bool check_start = true;
};

// `patch` over `base`: where both are objects, key by key (recursively); anywhere else the patch's value
// replaces the base's whole.
nlohmann::json merge_control_patch(const nlohmann::json& base, const nlohmann::json& patch);

// The entries of `contenders` (the file's list), in order. An entry with "run" (a run folder) or
// "trajectory" (a .npy or .csv file, with "save_every" and "check_start") is a method polywall does not
// simulate: it takes no "method" or "control". Fails with the entry's path on a name outside
// 1 to 40 of [a-z0-9_-], a repeated name, a method polywall does not have, a method without parameters
// under `methods` (`scenario` has them read), an unknown key, or a patch that is not an object.
std::vector<ContenderEntry> read_contender_entries(const JsonReader<nlohmann::json>& rd,
                                                   const nlohmann::json& list,
                                                   const nlohmann::json& base_control,
                                                   const Scenario& scenario);

// The scenario's methods as contenders, the comparison of a file without `contenders`.
std::vector<Contender> default_contenders(const Scenario& scenario);

}  // namespace polywall
