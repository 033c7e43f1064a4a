#include "report/html_verdict.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include "report/contender_style.h"
#include "report/html_text.h"
#include "scenario/text.h"
#include "sim/metrics_table.h"

namespace polywall::report {
namespace {

// A metric of a run as a number, read through the metrics table; nothing where it does not apply.
std::optional<double> number(const Metrics& m, std::string_view key) {
  const MetricDef* def = find_metric(key);
  return def ? metric_number(metric_value(*def, m)) : std::nullopt;
}

// The collision counts the verdict names, and what one of each is called.
constexpr std::pair<std::string_view, std::string_view> kCollisionSteps[] = {
    {"robot_robot.collision_pair_steps", "robot–robot collision step"},
    {"robot_obstacle.collision_robot_steps", "robot–wall collision step"},
};

// A run avoids every collision when its collision counts are zero (stuck robots are a failure of
// another kind, named in a clause of their own).
bool collides(const Metrics& m) {
  for (const auto& [key, noun] : kCollisionSteps)
    if (number(m, key).value_or(0) > 0) return true;
  return false;
}

// "9 potential robots are stuck before the obstacles (the first is robot 1)", one per method with any.
std::vector<std::string> stuck_clauses(const std::vector<const RunResult*>& runs) {
  std::vector<std::string> parts;
  for (const RunResult* r : runs) {
    const long long n = static_cast<long long>(number(r->metrics, "stuck.robots").value_or(0));
    if (n > 0)
      parts.push_back(fmt::format("{} {} robot{} stuck before the obstacles (the first is robot {})", n,
                                  run_name(*r), n == 1 ? " is" : "s are",
                                  r->metrics.stuck_first_id.value_or(0)));
  }
  return parts;
}

// "12 polygon_wall robots are still behind the obstacles at the last step", one per method with any: a
// swarm held back (by a filter, a trap) must show in the verdict even when nothing collided.
std::vector<std::string> behind_clauses(const std::vector<const RunResult*>& runs) {
  std::vector<std::string> parts;
  for (const RunResult* r : runs) {
    const long long n = static_cast<long long>(number(r->metrics, "behind.robots").value_or(0));
    if (n > 0)
      parts.push_back(fmt::format("{} {} robot{} still behind the obstacles at the last step", n,
                                  run_name(*r), n == 1 ? " is" : "s are"));
  }
  return parts;
}

// "the safety filter changed 1406 potential robot-steps (the largest correction 0.138) and 4336
// polygon_wall robot-steps (...)", over the methods run with the filter; nothing without it.
std::vector<std::string> safety_clauses(const std::vector<const RunResult*>& runs) {
  std::string c;
  for (const RunResult* r : runs) {
    const auto changed = number(r->metrics, "safety.changed_steps");
    if (!changed) continue;
    c += fmt::format("{}{} {} robot-step{}", c.empty() ? "the safety filter changed " : " and ", *changed,
                     run_name(*r), *changed == 1 ? "" : "s");
    if (*changed > 0)
      c += fmt::format(" (the largest correction {})",
                       format_number(number(r->metrics, "safety.correction_max").value_or(NAN), 3));
    const double zeroed = number(r->metrics, "safety.zeroed_steps").value_or(0);
    if (zeroed > 0) c += fmt::format(", stopping {} for rounding", zeroed);
  }
  return c.empty() ? std::vector<std::string>{} : std::vector<std::string>{c};
}

std::string collision_text(const Metrics& m) {
  std::vector<std::string> parts;
  for (const auto& [key, noun] : kCollisionSteps) {
    const long long n = static_cast<long long>(number(m, key).value_or(0));
    if (n > 0) parts.push_back(fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s"));
  }
  return parts.size() == 2 ? parts[0] + " and " + parts[1] : parts.empty() ? "no collision" : parts[0];
}

// "0.4% shorter" / "1.2% longer"; below the display precision the two are called equal.
std::string relative(double ours, double theirs, const char* less, const char* more) {
  const double pct = (ours - theirs) / theirs * 100;
  if (std::abs(pct) < 0.05) return "";
  return fmt::format("{}% {}", format_number(std::abs(pct), 2), pct < 0 ? less : more);
}

// The verdict of any number of contenders: which avoid every collision and which do not, which leave
// robots behind, what the filter did, which detours least and which passes closest to the walls. No
// clause assumes two.
std::string contenders_verdict(const std::vector<const RunResult*>& runs, bool has_obstacles) {
  // Runs under their methods' names (ORCA beside the paper's pair) are methods; named ones contenders.
  bool by_method = true;
  for (const RunResult* r : runs) by_method = by_method && !renamed(*r);
  const char* each = by_method ? "method" : "contender";
  std::vector<std::string> clauses, free, colliding;
  for (const RunResult* r : runs)
    (collides(r->metrics) ? colliding : free)
        .push_back(collides(r->metrics) ? fmt::format("{} ({})", run_name(*r), collision_text(r->metrics))
                                        : run_name(*r));
  if (colliding.empty())
    clauses.push_back(runs.size() == 1 ? fmt::format("{} avoids every collision", free[0])
                                       : fmt::format("Every {} avoids every collision", each));
  else if (free.empty())
    clauses.push_back(fmt::format("Every {} collides: {}", each, joined_words(colliding)));
  else
    clauses.push_back(fmt::format("{} avoid{} every collision; {} collide{}", joined_words(free),
                                  free.size() == 1 ? "s" : "", joined_words(colliding),
                                  colliding.size() == 1 ? "s" : ""));
  // Which leave robots behind, how many, and how many of those a trap holds (stuck).
  std::vector<std::string> behind;
  for (const RunResult* r : runs) {
    const long long n = static_cast<long long>(number(r->metrics, "behind.robots").value_or(0));
    const long long stuck = static_cast<long long>(number(r->metrics, "stuck.robots").value_or(0));
    if (n == 0) continue;
    behind.push_back(stuck > 0 ? fmt::format("{} ({}, {} of them stuck)", run_name(*r), n, stuck)
                               : fmt::format("{} ({})", run_name(*r), n));
  }
  if (behind.empty())
    clauses.push_back(runs.size() == 1 ? "it brings every robot past the obstacles"
                                       : fmt::format("every {} brings every robot past the obstacles", each));
  else
    clauses.push_back(
        fmt::format("robots are left behind the obstacles at the last step by {}", joined_words(behind)));
  for (auto& c : safety_clauses(runs)) clauses.push_back(std::move(c));
  // The least detour, and those within 0.05% of it share it.
  if (runs.size() > 1) {
    double least = INFINITY, most = -INFINITY;
    for (const RunResult* r : runs) {
      const double d = number(r->metrics, "detour.mean").value_or(NAN);
      least = std::min(least, d);
      most = std::max(most, d);
    }
    std::vector<std::string> best;
    for (const RunResult* r : runs)
      if (relative(number(r->metrics, "detour.mean").value_or(NAN), least, "", "").empty())
        best.push_back(run_name(*r));
    if (best.size() == runs.size())
      clauses.push_back("their mean detours are equal to within 0.05%");
    else
      clauses.push_back(fmt::format("{} detour{} least (mean detour {}; the longest {})", joined_words(best),
                                    best.size() == 1 ? "s" : "", format_number(least, 4),
                                    format_number(most, 4)));
  }
  if (has_obstacles && runs.size() > 1) {
    const RunResult* closest = nullptr;
    for (const RunResult* r : runs) {
      const auto w = number(r->metrics, "robot_obstacle.min_distance");
      if (w && (!closest || *w < *number(closest->metrics, "robot_obstacle.min_distance"))) closest = r;
    }
    if (closest)
      clauses.push_back(
          fmt::format("{} passes closest to the walls ({})", run_name(*closest),
                      format_number(*number(closest->metrics, "robot_obstacle.min_distance"), 3)));
  }
  std::string s;
  for (size_t i = 0; i < clauses.size(); ++i) s += (i ? "; " : "") + clauses[i];
  return s + ".";
}

}  // namespace

std::string verdict(const std::vector<const RunResult*>& runs, bool has_obstacles) {
  // The paper's pair, or one of its methods alone, gets the paper's comparison; any other set (contenders,
  // ORCA beside them) the sentences written for any number.
  if (runs.size() > 1 ? !paper_pair(runs) : !runs.empty() && !paper_method(*runs[0]))
    return contenders_verdict(runs, has_obstacles);
  const RunResult* pot = nullptr;
  const RunResult* pw = nullptr;
  for (const RunResult* r : runs) (r->method == Method::potential ? pot : pw) = r;
  if (!pot || !pw) {
    std::string s;
    for (const RunResult* r : runs)
      s += fmt::format("{}{} has {}.", s.empty() ? "" : " ", run_name(*r), collision_text(r->metrics));
    for (const auto& c : stuck_clauses(runs)) s += " " + c + ".";
    for (const auto& c : behind_clauses(runs)) s += " " + c + ".";
    for (std::string c : safety_clauses(runs)) {
      c[0] = 'T';  // a sentence of its own here
      s += " " + c + ".";
    }
    return s.empty() ? "No method was run." : s;
  }
  const Metrics& a = pot->metrics;
  const Metrics& b = pw->metrics;
  std::vector<std::string> clauses;
  if (!collides(a) && !collides(b))
    clauses.push_back("Both methods avoid every collision");
  else if (!collides(b))
    clauses.push_back(
        fmt::format("polygon_wall avoids every collision, while potential has {}", collision_text(a)));
  else if (!collides(a))
    clauses.push_back(
        fmt::format("potential avoids every collision, while polygon_wall has {}", collision_text(b)));
  else
    clauses.push_back(fmt::format("Both methods collide: potential has {}, polygon_wall {}",
                                  collision_text(a), collision_text(b)));

  for (auto& c : stuck_clauses(runs)) clauses.push_back(std::move(c));
  for (auto& c : behind_clauses(runs)) clauses.push_back(std::move(c));
  for (auto& c : safety_clauses(runs)) clauses.push_back(std::move(c));

  // "it" stands for polygon_wall only right after a clause about polygon_wall.
  bool about_pw = false;
  auto subject = [&] {
    const char* s = about_pw ? "it" : "polygon_wall";
    about_pw = true;
    return s;
  };
  const std::string detour = relative(number(b, "detour.mean").value_or(NAN),
                                      number(a, "detour.mean").value_or(NAN), "shorter", "longer");
  if (detour.empty()) {
    clauses.push_back("their mean detours are equal to within 0.05%");
  } else {
    clauses.push_back(fmt::format("polygon_wall's mean detour is {}", detour));
    about_pw = true;
  }
  const auto wall_a = number(a, "robot_obstacle.min_distance"),
             wall_b = number(b, "robot_obstacle.min_distance");
  if (has_obstacles && wall_a && wall_b && *wall_a != *wall_b)
    clauses.push_back(fmt::format("{} passes {} the walls (closest {} against {})", subject(),
                                  *wall_b < *wall_a ? "closer to" : "farther from", format_number(*wall_b, 3),
                                  format_number(*wall_a, 3)));
  const int params_a = static_cast<int>(*number(a, "tunable_parameters"));
  const int params_b = static_cast<int>(*number(b, "tunable_parameters"));
  if (params_a != params_b)
    clauses.push_back(fmt::format("{} needs {} tunable parameter{} against {}", subject(), params_b,
                                  params_b == 1 ? "" : "s", params_a));
  else
    clauses.push_back(fmt::format("both need {} tunable parameters", params_b));

  std::string s;
  for (size_t i = 0; i < clauses.size(); ++i) s += (i ? "; " : "") + clauses[i];
  return s + ".";
}

}  // namespace polywall::report
