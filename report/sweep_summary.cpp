#include "report/sweep_summary.h"

#include <fmt/format.h>

#include <cmath>

#include "report/html_text.h"
#include "scenario/text.h"

namespace polywall::report {

bool collided(const SweepRow& row) {
  if (row.diverged) return false;
  return row.get(kColPairSteps) > 0 || row.get(kColWallSteps) > 0;
}

bool collision_free(const SweepRow& row) {
  if (row.diverged || !std::isfinite(row.get(kColPairSteps))) return false;
  return !collided(row);
}

StudySummary summarise(const SweepData& data, const SweepStudy& study) {
  StudySummary s;
  s.study = &study;
  for (const SweepRow& r : data.rows)
    if (r.study == study.name) s.rows.push_back(&r);
  for (const SweepRow* r : s.rows) {
    s.diverged += r->diverged;
    if (!collision_free(*r)) continue;
    ++s.collision_free;
    const double d = r->get(kColDetourMean);
    if (std::isfinite(d) && (!s.best || d < s.best->get(kColDetourMean))) s.best = r;
  }
  if (s.best) {
    const double limit = s.best->get(kColDetourMean) * (1 + kNearBest);
    for (const SweepRow* r : s.rows) s.near_best += collision_free(*r) && r->get(kColDetourMean) <= limit;
  }
  return s;
}

std::vector<std::pair<size_t, size_t>> pair_studies(const std::vector<SweepStudy>& studies) {
  std::vector<std::pair<size_t, size_t>> out;
  std::vector<bool> used(studies.size(), false);
  for (size_t i = 0; i < studies.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    size_t partner = kNoStudy;
    // The paper's claim compares the two methods; a study of contenders is shown on its own.
    for (size_t j = i + 1; j < studies.size() && partner == kNoStudy && studies[i].of_method(); ++j)
      if (!used[j] && studies[j].of_method() && studies[j].scenario == studies[i].scenario &&
          studies[j].method != studies[i].method)
        partner = j;
    if (partner != kNoStudy) used[partner] = true;
    out.emplace_back(i, partner);
  }
  return out;
}

std::string axis_symbol(const std::string& path) {
  if (path.rfind("methods.", 0) != 0) return path;
  return path.substr(path.rfind('.') + 1);
}

std::string cell_text(const SweepStudy& study, const SweepRow& row) {
  std::string out;
  for (size_t k = 0; k < study.axes.size(); ++k)
    out += fmt::format("{}{} = {}", k ? ", " : "", axis_symbol(study.axes[k].path),
                       axis_value_text(study.axes[k], row.cell[k], 4));
  return out;
}

namespace {

std::string share(const StudySummary& s) {
  return fmt::format("{} of {} runs ({}%)", s.collision_free, s.rows.size(),
                     format_number(100 * s.free_fraction(), 3));
}

std::string axes_of(const SweepStudy& s) {
  std::vector<std::string> symbols;
  for (const auto& axis : s.axes) symbols.push_back(axis_symbol(axis.path));
  return joined_words(symbols);
}

std::string method_words(Method m) {
  return m == Method::potential ? "the potential method" : "polygon_wall";
}

}  // namespace

std::string comparison_sentence(const StudySummary& a, const StudySummary& b) {
  // polygon_wall first: the claim under test is about it.
  const StudySummary& w = a.study->method == Method::polygon_wall ? a : b;
  const StudySummary& p = &w == &a ? b : a;
  std::string out = fmt::format(
      "On {}, polygon_wall is collision-free in {} of its grid over {} (study {}); the potential method in "
      "{} "
      "over {} (study {}).",
      w.study->scenario, share(w), axes_of(*w.study), w.study->name, share(p), axes_of(*p.study),
      p.study->name);
  const double tw = w.rows.empty() ? NAN : w.rows.front()->get(kColTunable);
  const double tp = p.rows.empty() ? NAN : p.rows.front()->get(kColTunable);
  if (std::isfinite(tw) && std::isfinite(tp))
    out += fmt::format(" It has {} tunable parameters to the potential's {}.", tw, tp);
  const double fw = w.free_fraction(), fp = p.free_fraction();
  if (fw > fp)
    out += " Measured this way, polygon_wall is the easier method to design here, as the paper claims.";
  else if (fp > fw)
    out += " Measured this way, " + method_words(Method::potential) +
           " is the easier one to design here, contrary to the paper's claim.";
  else
    out += " Measured this way, neither method is easier to design here.";
  return out;
}

}  // namespace polywall::report
