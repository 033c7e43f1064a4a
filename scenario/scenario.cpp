#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "scenario/scenario.h"

namespace polywall {

const char* method_name(Method m) {
  switch (m) {
    case Method::potential:
      return "potential";
    case Method::polygon_wall:
      return "polygon_wall";
    case Method::orca:
      return "orca";
  }
  return "polygon_wall";
}

std::string collision_label(const CollisionDef& c) {
  if (c.law == CollisionLaw::gaussian) return "gaussian";
  if (c.solver == PressureSolver::central) return "mps central";
  return fmt::format("mps distributed, {} round{}", c.rounds, c.rounds == 1 ? "" : "s");
}

std::optional<Method> parse_method(const std::string& s) {
  for (Method m : kAllMethods)
    if (s == method_name(m)) return m;
  return std::nullopt;
}

Scenario contender_scenario(const Scenario& sc, const Contender& c) {
  Scenario out = sc;
  out.control = c.control;
  out.hash = c.hash;
  out.contenders = {c};
  out.named_contenders = false;
  return out;
}

const Contender* find_contender(const Scenario& sc, const std::string& name) {
  for (const Contender& c : sc.contenders)
    if (c.name == name) return &c;
  return nullptr;
}

std::string read_scenario_text(const std::string& path) {
  // An ifstream opens a folder and reads nothing from it, which would read as empty JSON.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError(fmt::format("{}: is a folder; expected a scenario file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(fmt::format("{}: cannot open the scenario file", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(fmt::format("{}: cannot read the scenario file", path));
  return text.str();
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_scenario_text(path), path); }

}  // namespace polywall
