#include "app/run_plan.h"

#include <fmt/format.h>

#include "app/cli.h"

namespace polywall::app {

std::vector<Method> select_methods(const Scenario& sc, const std::string& choice) {
  if (choice == "both") return sc.methods();
  auto m = parse_method(choice);
  if (!m) throw InputError(fmt::format("--method {}: expected potential, polygon_wall or both", choice));
  if (!sc.has_method(*m))
    throw InputError(
        fmt::format("--method {}: {} defines no methods.{} parameters", choice, sc.source, choice));
  return {*m};
}

}  // namespace polywall::app
