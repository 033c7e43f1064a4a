#include "app/run_plan.h"

#include <fmt/format.h>

#include <algorithm>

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

std::vector<Contender> select_contenders(const Scenario& sc, const std::string& method_choice,
                                         const std::string& names) {
  std::vector<Contender> picked;
  for (size_t start = 0; !names.empty() && start <= names.size();) {
    const size_t end = std::min(names.find(',', start), names.size());
    const std::string name = names.substr(start, end - start);
    start = end + 1;
    const Contender* c = find_contender(sc, name);
    if (!c) {
      std::string known;
      for (const Contender& k : sc.contenders) known += (known.empty() ? "" : ", ") + k.name;
      throw InputError(fmt::format("--contenders {}: {} has no contender \"{}\" (it has {})", names,
                                   sc.source, name, known));
    }
    if (std::none_of(picked.begin(), picked.end(), [&](const Contender& o) { return o.name == name; }))
      picked.push_back(*c);
  }
  if (names.empty()) picked = sc.contenders;
  if (method_choice == "both") return picked;
  const Method m = select_methods(sc, method_choice).front();
  std::vector<Contender> out;
  for (const Contender& c : picked)
    if (c.method == m) out.push_back(c);
  if (out.empty())
    throw InputError(fmt::format("--method {}: no contender{} of {} runs it", method_choice,
                                 names.empty() ? "" : " in --contenders", sc.source));
  return out;
}

}  // namespace polywall::app
