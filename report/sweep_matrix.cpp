#include "report/sweep_matrix.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "report/html_text.h"
#include "report/sweep_summary.h"

namespace polywall::report {

namespace {

size_t index_of(std::vector<std::string>& list, const std::string& s) {
  auto it = std::find(list.begin(), list.end(), s);
  if (it != list.end()) return static_cast<size_t>(it - list.begin());
  list.push_back(s);
  return list.size() - 1;
}

// A contender axis makes groups, not an axis of the matrix.
bool matrix_axis(const SweepStudy& s, const SweepAxis& a) {
  return !a.labels.empty() && !(a.path == kContenderAxisPath && !s.contenders.empty());
}

std::vector<std::string> labelled_paths(const SweepStudy& s) {
  std::vector<std::string> out;
  for (const SweepAxis& a : s.axes)
    if (matrix_axis(s, a)) out.push_back(a.path);
  return out;
}

// The column of a run: its group, then its label on each axis, the last axis fastest.
size_t column_of(const SweepMatrix& m, size_t group, const std::vector<size_t>& label) {
  size_t c = group;
  for (size_t k = 0; k < m.axes.size(); ++k) c = c * m.labels[k].size() + label[k];
  return c;
}

// The product of the sizes of axes `first`, first + 1, ...: the columns one value of axis first - 1
// spans (one method's columns for first = 0).
size_t span_of(const SweepMatrix& m, size_t first) {
  size_t n = 1;
  for (size_t k = first; k < m.axes.size(); ++k) n *= m.labels[k].size();
  return n;
}

// A count for a narrow cell: whole below 10,000, else 12k or 4.1M.
std::string count_text(double n) {
  if (n < 1e4) return fmt::format("{:.0f}", n);
  if (n < 1e6) return fmt::format("{:.0f}k", n / 1e3);
  return format_number(n / 1e6, 2) + "M";
}

const char* state_class(CellState s) {
  switch (s) {
    case CellState::missing:
      return "mx-none";
    case CellState::diverged:
      return "mx-diverged";
    case CellState::collision_free:
      return "mx-free";
    case CellState::collided:
      return "mx-collided";
    case CellState::stalled:
      return "mx-stalled";
    case CellState::collided_and_stalled:
      return "mx-collided mx-stalled";
  }
  return "";
}

std::string closest_text(const SweepRow& r) {
  std::string out = "pair " + format_number(r.get(kColMinPair), 2);
  if (std::isfinite(r.get(kColMinWall))) out += ", wall " + format_number(r.get(kColMinWall), 2);
  return out;
}

std::string cell_html(const SweepRow* r, size_t column, const SweepMatrix& m) {
  const CellState s = cell_state(r);
  const bool group = column % span_of(m, 0) == 0;  // the first column of a method
  std::string cls = state_class(s);
  if (group) cls += " mx-edge";
  if (s == CellState::missing) return fmt::format("<td class=\"{}\">no run</td>", cls);
  if (s == CellState::diverged) return fmt::format("<td class=\"{}\">&#9888; diverged</td>", cls);
  std::string body;
  if (s == CellState::collision_free || s == CellState::stalled)
    body = "<b>&#10003; collision-free</b>";
  else {
    body = "<b>&#10007; collided</b>";
    const double pairs = r->get(kColPairSteps), walls = r->get(kColWallSteps);
    if (pairs > 0) body += fmt::format("<br>{} pair-steps", count_text(pairs));
    if (walls > 0) body += fmt::format("<br>{} wall-steps", count_text(walls));
  }
  if (s == CellState::stalled || s == CellState::collided_and_stalled)
    body += fmt::format("<br><b class=\"mx-behind\">&#8856; stalled: {} behind</b>",
                        count_text(r->get(kColBehind)));
  body += fmt::format("<br><span class=\"mx-closest\">{}</span>", closest_text(*r));
  return fmt::format("<td class=\"{}\" title=\"{}\">{}</td>", cls, html_escape(r->run_id), body);
}

std::string header_html(const SweepMatrix& m) {
  std::string out = fmt::format("<thead>\n<tr><th scope=\"row\" class=\"mx-level\">{}</th>",
                                m.by_contender ? "contender" : "method");
  const size_t per_method = span_of(m, 0);
  for (size_t g = 0; g < m.groups.size(); ++g)
    out += fmt::format("<th scope=\"colgroup\" colspan=\"{}\" class=\"mx-edge m-{}\">{}</th>", per_method,
                       method_name(m.group_methods[g]), html_escape(m.groups[g]));
  out += "</tr>\n";
  for (size_t k = 0; k < m.axes.size(); ++k) {
    out +=
        fmt::format("<tr><th scope=\"row\" class=\"mx-level\"><code>{}</code></th>", html_escape(m.axes[k]));
    const size_t span = span_of(m, k + 1);
    for (size_t c = 0; c < m.columns(); c += span) {
      const size_t label = (c / span) % m.labels[k].size();
      out += fmt::format("<th scope=\"{}\"{} class=\"{}\">{}</th>", span > 1 ? "colgroup" : "col",
                         span > 1 ? fmt::format(" colspan=\"{}\"", span) : "",
                         c % per_method == 0 ? "mx-edge" : "", html_escape(m.labels[k][label]));
    }
    out += "</tr>\n";
  }
  return out + "</thead>\n";
}

// Per column, the scenarios without a collision, and of those the ones that came through (none behind),
// of those it ran.
std::string footer_html(const SweepMatrix& m) {
  std::string out = "<tfoot>\n";
  for (const bool through : {false, true}) {
    out += fmt::format("<tr><th scope=\"row\">{}</th>",
                       through ? "collision-free, none behind" : "collision-free");
    for (size_t c = 0; c < m.columns(); ++c) {
      size_t ran = 0, counted = 0;
      for (size_t s = 0; s < m.scenarios.size(); ++s) {
        const CellState st = cell_state(m.at(s, c));
        ran += st != CellState::missing;
        counted += st == CellState::collision_free || (!through && st == CellState::stalled);
      }
      out += fmt::format("<td class=\"num{}\">{} of {}</td>", c % span_of(m, 0) == 0 ? " mx-edge" : "",
                         counted, ran);
    }
    out += "</tr>\n";
  }
  return out + "</tfoot>\n";
}

}  // namespace

bool categorical(const SweepStudy& study) {
  bool varies = false;
  for (const SweepAxis& a : study.axes) {
    if (a.values.size() < 2) continue;
    if (a.labels.empty()) return false;
    varies = true;
  }
  return varies;
}

size_t SweepMatrix::columns() const {
  size_t n = groups.size();
  for (const auto& l : labels) n *= l.size();
  return n;
}

std::vector<SweepMatrix> sweep_matrices(const SweepData& sweep) {
  std::vector<SweepMatrix> out;
  // First the shape of each matrix (its axes, labels, methods and scenarios), then its cells.
  std::vector<std::pair<const SweepStudy*, size_t>> member;
  for (const SweepStudy& s : sweep.studies) {
    if (!categorical(s)) continue;
    const std::vector<std::string> paths = labelled_paths(s);
    auto it = std::find_if(out.begin(), out.end(), [&](const SweepMatrix& m) { return m.axes == paths; });
    if (it == out.end()) {
      out.push_back(SweepMatrix{});
      it = out.end() - 1;
      it->axes = paths;
      it->labels.resize(paths.size());
    }
    it->by_contender = it->by_contender || !s.of_method();
    for (const SweepRow& r : sweep.rows)
      if (r.study == s.name && std::find(it->groups.begin(), it->groups.end(), r.label()) == it->groups.end())
        it->groups.push_back(r.label()), it->group_methods.push_back(r.method);
    index_of(it->scenarios, s.scenario);
    size_t k = 0;
    for (const SweepAxis& a : s.axes) {
      if (!matrix_axis(s, a)) continue;
      for (const std::string& l : a.labels) index_of(it->labels[k], l);
      ++k;
    }
    member.emplace_back(&s, static_cast<size_t>(it - out.begin()));
  }
  for (SweepMatrix& m : out) m.cells.assign(m.scenarios.size() * m.columns(), nullptr);
  for (const auto& [study, which] : member) {
    SweepMatrix& m = out[which];
    const size_t scenario = index_of(m.scenarios, study->scenario);
    for (const SweepRow& r : sweep.rows) {
      if (r.study != study->name) continue;
      const size_t group = index_of(m.groups, r.label());
      std::vector<size_t> label;
      for (size_t a = 0; a < study->axes.size(); ++a)
        if (matrix_axis(*study, study->axes[a]))
          label.push_back(index_of(m.labels[label.size()], study->axes[a].labels[r.cell[a]]));
      m.cells[scenario * m.columns() + column_of(m, group, label)] = &r;
    }
  }
  return out;
}

std::vector<SweepMatrix> readable_slices(const SweepMatrix& m) {
  if (m.columns() <= kMatrixColumns) return {m};
  std::vector<SweepMatrix> out;
  const auto add = [&](const SweepMatrix& s) {
    for (SweepMatrix& narrower : readable_slices(s)) out.push_back(std::move(narrower));
  };
  // The slice's shape: m's, with `cells` to fill and `slice` naming what it fixes.
  const auto part = [&](const std::string& what) {
    SweepMatrix s = m;
    s.slice = m.slice + (m.slice.empty() ? "" : ", ") + what;
    s.cells.clear();
    return s;
  };
  if (m.groups.size() > 1) {  // one table per method (or contender) first: its columns are contiguous
    const size_t span = m.columns() / m.groups.size();
    for (size_t g = 0; g < m.groups.size(); ++g) {
      SweepMatrix s = part(m.groups[g]);
      s.groups = {m.groups[g]};
      s.group_methods = {m.group_methods[g]};
      for (size_t r = 0; r < m.scenarios.size(); ++r)
        for (size_t c = 0; c < span; ++c) s.cells.push_back(m.at(r, g * span + c));
      add(s);
    }
    return out;
  }
  if (m.axes.empty()) return {m};
  const size_t last = m.axes.size() - 1, width = m.labels[last].size();
  for (size_t l = 0; l < width; ++l) {
    SweepMatrix s = part(m.axes[last] + " = " + m.labels[last][l]);
    s.axes.pop_back();
    s.labels.pop_back();
    // The last axis runs fastest (column_of): this label's columns are every width-th from l.
    for (size_t r = 0; r < m.scenarios.size(); ++r)
      for (size_t c = 0; c < m.columns(); c += width) s.cells.push_back(m.at(r, c + l));
    add(s);
  }
  return out;
}

CellState cell_state(const SweepRow* row) {
  if (!row) return CellState::missing;
  if (row->diverged) return CellState::diverged;
  const double behind = row->get(kColBehind);
  const bool stalled = std::isfinite(behind) && behind > 0;
  if (collided(*row)) return stalled ? CellState::collided_and_stalled : CellState::collided;
  return stalled ? CellState::stalled : CellState::collision_free;
}

std::string sweep_matrix_html(const SweepMatrix& m) {
  std::string out =
      "<p class=\"mx-legend\"><span class=\"mx-free\">&#10003; collision-free</span> no two robots closer "
      "than 2r, no robot closer than r to a wall; <span class=\"mx-collided\">&#10007; collided</span> with "
      "the "
      "robot-robot pair-steps and robot-wall robot-steps counted; <span class=\"mx-stalled\">&#8856; "
      "stalled</span> robots not past the obstacles at the last step (<code>behind</code>); under each, the "
      "closest approach of a pair and to a wall.</p>\n";
  out += "<div class=\"mx-wrap\"><table class=\"matrix\">\n" + header_html(m) + "<tbody>\n";
  for (size_t s = 0; s < m.scenarios.size(); ++s) {
    out += fmt::format("<tr><th scope=\"row\">{}</th>", html_escape(m.scenarios[s]));
    for (size_t c = 0; c < m.columns(); ++c) out += cell_html(m.at(s, c), c, m);
    out += "</tr>\n";
  }
  return out + "</tbody>\n" + footer_html(m) + "</table></div>\n";
}

}  // namespace polywall::report
