// What a study's grid says, in numbers a table and a sentence can hold: how much of it is collision-free,
// how much of that is as good as the best run, and which run is best. Computed from results.csv's
// metrics alone.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/sweep_data.h"

namespace polywall::report {

// Mean detours within this share of the best collision-free one count as "as good as the best": a
// difference a reader would not pick one gain over another for.
inline constexpr double kNearBest = 0.01;

// No robot-robot and no robot-wall collision in a run that did not diverge. A run without obstacles
// (no wall-collision value) is judged on its robot-robot collisions.
bool collision_free(const SweepRow& row);
// Any collision counted in a run that did not diverge.
bool collided(const SweepRow& row);

struct StudySummary {
  const SweepStudy* study = nullptr;
  std::vector<const SweepRow*> rows;  // the study's runs, in plan order
  size_t diverged = 0;
  size_t collision_free = 0;
  size_t near_best = 0;            // collision-free with a mean detour within kNearBest of the best
  const SweepRow* best = nullptr;  // the collision-free run of lowest mean detour (first on a tie)

  double free_fraction() const { return rows.empty() ? 0 : double(collision_free) / double(rows.size()); }
  double near_best_fraction() const { return rows.empty() ? 0 : double(near_best) / double(rows.size()); }
};

StudySummary summarise(const SweepData& data, const SweepStudy& study);

// Studies to show side by side: one of each method on the same scenario, paired in plan order. A study
// without a partner is paired with nothing (second == npos).
std::vector<std::pair<size_t, size_t>> pair_studies(const std::vector<SweepStudy>& studies);
inline constexpr size_t kNoStudy = static_cast<size_t>(-1);

// The short name of an axis for text: a method parameter's own symbol ("k_w"), else the whole path.
std::string axis_symbol(const std::string& path);

// "k_w = 0.4, H = 1": the run's axis values.
std::string cell_text(const SweepStudy& study, const SweepRow& row);

// The paper's "easier to design" claim, measured: the two methods' collision-free fractions side by side,
// and which is larger. Plain text.
std::string comparison_sentence(const StudySummary& a, const StudySummary& b);

}  // namespace polywall::report
