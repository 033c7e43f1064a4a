#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "python/bindings.h"
#include "scenario/json_text.h"
#include "scenario/scenario.h"
#include "scenario/scenario_paths.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

std::vector<std::string> method_names(const Scenario& sc) {
  std::vector<std::string> out;
  for (Method m : sc.methods()) out.emplace_back(method_name(m));
  return out;
}

std::string describe(const PyScenario& s) {
  const Scenario& sc = s.scenario;
  return fmt::format("<polywall.Scenario '{}': {} robots, {} steps, {} obstacles, methods {}>", sc.name,
                     sc.swarm.count(), sc.steps, sc.obstacles.size(), fmt::join(method_names(sc), ", "));
}

// A Python value as JSON: what json.dumps makes of it, numpy scalars and arrays included (as their tolist()).
nlohmann::json to_json(const py::handle& value, const std::string& where) {
  const py::object dumps = py::module_::import("json").attr("dumps");
  const py::cpp_function plain([](const py::object& o) -> py::object {
    if (!py::hasattr(o, "tolist"))
      throw py::type_error(fmt::format("{} is not a JSON value", py::repr(o).cast<std::string>()));
    return o.attr("tolist")();
  });
  try {
    return nlohmann::json::parse(
        dumps(value, py::arg("default") = plain, py::arg("allow_nan") = false).cast<std::string>());
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
    throw ScenarioError(fmt::format("{}: {}", where, py::str(e.value()).cast<std::string>()));
  }
}

PyScenario with_values(const PyScenario& s, const py::dict& values) {
  const std::string& source = s.scenario.source;
  nlohmann::json doc = parse_json_text(s.text, source);
  for (const auto& [key, value] : values) {
    const std::string path = py::str(key);
    // An absent last key may be an optional scenario key (theta_s, view); parse_scenario rejects any other.
    try {
      set_json_path(doc, path, to_json(value, fmt::format("{}: {}", source, path)), PathMode::new_last_key);
    } catch (const JsonPathError& e) {  // its message names the path; this one names the file too
      throw ScenarioError(fmt::format("{}: {}", source, e.what()));
    }
  }
  std::string text = doc.dump(2);
  Scenario sc = parse_scenario(text, source);
  return PyScenario{std::move(sc), std::move(text)};
}

}  // namespace

void add_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario",
                         "A validated scenario (the plain description of one experiment). Made by "
                         "load_scenario or parse_scenario, never half-valid; immutable.")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.scenario.name; },
          "The scenario's name (default: the file's stem).")
      .def_property_readonly(
          "description", [](const PyScenario& s) { return s.scenario.description; },
          "Free text, may be empty.")
      .def_property_readonly(
          "source", [](const PyScenario& s) { return s.scenario.source; },
          "Where it came from (a path, or parse_scenario's source), as messages name it.")
      .def_property_readonly(
          "steps", [](const PyScenario& s) { return s.scenario.steps; },
          "K: the steps a run simulates by default.")
      .def_property_readonly(
          "robots", [](const PyScenario& s) { return s.scenario.swarm.count(); },
          "N: rows x cols of the swarm.")
      .def_property_readonly(
          "methods", [](const PyScenario& s) { return method_names(s.scenario); },
          "The methods it defines parameters for, of 'potential' and 'polygon_wall', in that order.")
      .def_property_readonly(
          "contenders",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const Contender& c : s.scenario.contenders) out.push_back(c.name);
            return out;
          },
          "What simulate compares, in order: the names of its `contenders`, or else its methods'.")
      .def_property_readonly(
          "tracked", [](const PyScenario& s) { return s.scenario.tracked; },
          "The tracked robots' 1-based ids (their distances are in Result.tracked).")
      .def_property_readonly(
          "hash", [](const PyScenario& s) { return s.scenario.hash; },
          "Hex digest of the canonical scenario: equal for scenarios that simulate alike.")
      .def_property_readonly(
          "text", [](const PyScenario& s) { return s.text; }, "The JSON text it was parsed from.")
      .def(
          "with_values", &with_values, py::arg("values"),
          "A new scenario with the values set at the given paths, validated again; this one is unchanged.\n\n"
          "values: {path: value}, paths as a sweep's axes name them: dotted keys and [i] list indices, e.g. "
          "{'methods.polygon_wall.k_w': 0.2, 'obstacles[0].vertices[1][0]': 47.5, 'swarm.rows': 10}. "
          "Values are anything json.dumps takes, and numpy numbers and arrays.\n\n"
          "Raises ScenarioError naming the path: a key that does not exist (with the nearest valid one), an "
          "index out of range, or a value the scenario rejects.")
      .def("__repr__", &describe);

  m.def(
      "load_scenario",
      [](const std::string& path) {
        std::string text = read_scenario_text(path);
        Scenario sc = parse_scenario(text, path);
        return PyScenario{std::move(sc), std::move(text)};
      },
      py::arg("path"),
      "Reads, parses and validates a scenario file exactly as the polywall command does.\n\n"
      "Raises ScenarioError naming the file, the JSON path and what was expected (an unknown key suggests "
      "the nearest valid one); the file's stem is the default name.");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& source) {
        return PyScenario{parse_scenario(text, source), text};
      },
      py::arg("text"), py::arg("source") = "<string>",
      "Parses and validates a scenario from JSON text; `source` stands for the file in messages and gives "
      "the default name.\n\nRaises ScenarioError, as load_scenario does.");
}

}  // namespace polywall::python
