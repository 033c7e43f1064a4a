#include "report/html_verdict.h"

#include <fmt/format.h>

#include <cmath>

#include "report/html_text.h"

namespace polywall::report {
namespace {

long long collisions(const Metrics& m) { return m.pair_collision_steps + m.wall_collision_steps; }

std::string collision_text(const Metrics& m) {
  std::vector<std::string> parts;
  if (m.pair_collision_steps > 0)
    parts.push_back(fmt::format("{} robot–robot collision step{}", m.pair_collision_steps,
                                m.pair_collision_steps == 1 ? "" : "s"));
  if (m.wall_collision_steps > 0)
    parts.push_back(fmt::format("{} robot–wall collision step{}", m.wall_collision_steps,
                                m.wall_collision_steps == 1 ? "" : "s"));
  return parts.size() == 2 ? parts[0] + " and " + parts[1] : parts.empty() ? "no collision" : parts[0];
}

// "0.4% shorter" / "1.2% longer"; below the display precision the two are called equal.
std::string relative(double ours, double theirs, const char* less, const char* more) {
  const double pct = (ours - theirs) / theirs * 100;
  if (std::abs(pct) < 0.05) return "";
  return fmt::format("{}% {}", format_number(std::abs(pct), 2), pct < 0 ? less : more);
}

}  // namespace

std::string verdict(const std::vector<const RunResult*>& runs, bool has_obstacles) {
  const RunResult* pot = nullptr;
  const RunResult* pw = nullptr;
  for (const RunResult* r : runs) (r->method == Method::potential ? pot : pw) = r;
  if (!pot || !pw) {
    std::string s;
    for (const RunResult* r : runs)
      s += fmt::format("{}{} has {}.", s.empty() ? "" : " ", method_name(r->method),
                       collision_text(r->metrics));
    return s.empty() ? "No method was run." : s;
  }
  const Metrics& a = pot->metrics;
  const Metrics& b = pw->metrics;
  std::vector<std::string> clauses;
  if (collisions(a) == 0 && collisions(b) == 0)
    clauses.push_back("Both methods avoid every collision");
  else if (collisions(b) == 0)
    clauses.push_back(
        fmt::format("polygon_wall avoids every collision, while potential has {}", collision_text(a)));
  else if (collisions(a) == 0)
    clauses.push_back(
        fmt::format("potential avoids every collision, while polygon_wall has {}", collision_text(b)));
  else
    clauses.push_back(fmt::format("Both methods collide: potential has {}, polygon_wall {}",
                                  collision_text(a), collision_text(b)));

  // "it" stands for polygon_wall only right after a clause about polygon_wall.
  bool about_pw = false;
  auto subject = [&] {
    const char* s = about_pw ? "it" : "polygon_wall";
    about_pw = true;
    return s;
  };
  const std::string detour = relative(b.detour_mean, a.detour_mean, "shorter", "longer");
  if (detour.empty()) {
    clauses.push_back("their mean detours are equal to within 0.05%");
  } else {
    clauses.push_back(fmt::format("polygon_wall's mean detour is {}", detour));
    about_pw = true;
  }
  if (has_obstacles && std::isfinite(a.min_wall_distance) && std::isfinite(b.min_wall_distance) &&
      a.min_wall_distance != b.min_wall_distance)
    clauses.push_back(fmt::format("{} passes {} the walls (closest {} against {})", subject(),
                                  b.min_wall_distance < a.min_wall_distance ? "closer to" : "farther from",
                                  format_number(b.min_wall_distance, 3),
                                  format_number(a.min_wall_distance, 3)));
  if (a.tunable_parameters != b.tunable_parameters)
    clauses.push_back(fmt::format("{} needs {} tunable parameter{} against {}", subject(),
                                  b.tunable_parameters, b.tunable_parameters == 1 ? "" : "s",
                                  a.tunable_parameters));
  else
    clauses.push_back(fmt::format("both need {} tunable parameters", b.tunable_parameters));

  std::string s;
  for (size_t i = 0; i < clauses.size(); ++i) s += (i ? "; " : "") + clauses[i];
  return s + ".";
}

}  // namespace polywall::report
