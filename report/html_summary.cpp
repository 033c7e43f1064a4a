#include "report/html_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "report/contender_style.h"
#include "report/html_tables.h"
#include "report/html_text.h"
#include "scenario/names.h"
#include "scenario/scenario_json.h"
#include "sim/metrics_table.h"

namespace polywall::report {

const std::vector<SummaryColumn> kSummaryColumns = {
    {"robot_robot.collision_pair_steps", "robot–robot collisions"},
    {"robot_obstacle.collision_robot_steps", "robot–wall collisions"},
    {"robot_obstacle.min_distance", "closest wall"},
    {"robot_robot.min_distance", "closest pair"},
    {"detour.mean", "mean detour"},
    {"cleared_step", "cleared at step"},
    {"stuck.robots", "stuck robots"},
    {"behind.robots", "robots behind"},
    {"safety.changed_steps", "filter's changed robot-steps"},
};

namespace {

using Runs = std::vector<const RunResult*>;

// The overlays as small pictures, the whole linking to the scenario's section.
std::string thumbnails(const ScenarioSection& s, const std::string& anchor) {
  std::string imgs;
  for (const Figure& f : s.overlays) {
    const int w = 64, h = f.width > 0 ? f.height * w / f.width : 36;
    imgs += fmt::format("<img src=\"{}\" alt=\"{}\" width=\"{}\" height=\"{}\">", html_escape(f.src),
                        html_escape(f.alt), w, h);
  }
  return fmt::format("<a class=\"thumbs\" href=\"#{}\">{}</a>", html_escape(anchor), imgs);
}

std::string cell(const MetricDef& def, const RunResult* run, const Runs& runs) {
  if (!run) return "<td class=\"num\">–</td>";
  const MetricValue value = metric_value(def, run->metrics);
  const std::optional<double> v = metric_number(value), best = best_value(def, runs);
  const bool is_best = best && v && *v == *best;
  const bool bad = def.role == MetricRole::collision && v && *v > 0;
  // A run that never cleared the obstacles says so in one word; other missing values do not apply.
  std::string text = std::holds_alternative<std::monostate>(value)
                         ? (def.key == "cleared_step" ? "never" : "–")
                         : html_escape(format_metric(def, value));
  std::string cls = "num";
  if (is_best) cls += " better";
  if (bad) cls += " bad";
  return fmt::format("<td class=\"{}\">{}{}</td>", cls, text,
                     is_best ? " <span class=\"mark\" title=\"better\">✓</span>" : "");
}

const RunResult* run_of(const Runs& runs, const std::string& name) {
  for (const RunResult* r : runs)
    if (run_name(*r) == name) return r;
  return nullptr;
}

// The page's run columns without contenders: the methods some section ran, in kAllMethods order (a
// method no scenario defines gets no column).
std::vector<std::string> run_columns(const std::vector<ScenarioSection>& sections) {
  std::vector<std::string> out;
  for (Method m : kAllMethods)
    for (const ScenarioSection& s : sections)
      if (run_of(s.runs, method_name(m))) {
        out.emplace_back(method_name(m));
        break;
      }
  return out;
}

nlohmann::ordered_json value_json(const MetricValue& v) {
  struct Json {
    nlohmann::ordered_json operator()(std::monostate) const { return nullptr; }
    nlohmann::ordered_json operator()(double x) const { return x; }
    nlohmann::ordered_json operator()(long long n) const { return n; }
    nlohmann::ordered_json operator()(const std::string& s) const { return s; }
    nlohmann::ordered_json operator()(const std::array<int, 2>& ids) const { return {ids[0], ids[1]}; }
    nlohmann::ordered_json operator()(const std::vector<int>& ids) const { return ids; }
  };
  return std::visit(Json{}, v);
}

// The scenario without its name, description, collision law and safety filter: scenarios that differ only
// in those (the Gaussian, mps central, mps distributed; the filter off and on) have one family and sit in
// adjacent rows.
std::string family_of(const Scenario& sc) {
  nlohmann::ordered_json j = scenario_to_json(sc);
  j.erase("name");
  j.erase("description");
  j["control"].erase("collision");
  j["control"].erase("safety");
  return j.dump();
}

// A summary row: its section, and whether it starts its family (drawn with a heavy top border).
struct SummaryRow {
  size_t section;
  bool family_start;
};

// The sections in the summary's order: as given, or (`grouped`, when laws or filters are shown) each family
// together in the order families first appear.
std::vector<SummaryRow> summary_rows(const std::vector<ScenarioSection>& sections, bool grouped) {
  std::vector<SummaryRow> rows;
  if (!grouped) {
    for (size_t i = 0; i < sections.size(); ++i) rows.push_back({i, false});
    return rows;
  }
  std::vector<std::string> families;
  for (const ScenarioSection& s : sections) families.push_back(family_of(*s.scenario));
  std::vector<char> placed(sections.size(), 0);
  for (size_t i = 0; i < sections.size(); ++i) {
    if (placed[i]) continue;
    for (size_t k = i; k < sections.size(); ++k)
      if (!placed[k] && families[k] == families[i]) {
        placed[k] = 1;
        rows.push_back({k, k == i});
      }
  }
  return rows;
}

bool any_mps(const std::vector<ScenarioSection>& sections) {
  for (const ScenarioSection& s : sections)
    if (s.scenario->control.collision.law == CollisionLaw::mps) return true;
  return false;
}

// A metric applies to a section when it does to its scenario or, with contenders, to a contender's own
// scenario (a contender may run the filter where the scenario's control does not).
bool applies_to_section(const MetricDef& def, const ScenarioSection& s) {
  const Scenario& sc = *s.scenario;
  if (metric_applies(def, sc)) return true;
  if (!sc.named_contenders) return false;
  for (const RunResult* r : s.runs)
    if (const Contender* c = find_contender(sc, r->contender);
        c && c->simulated() && metric_applies(def, contender_scenario(sc, *c)))
      return true;
  return false;
}

// The columns of the page: every one whose metric exists, the filter's only when a scenario has it.
std::vector<std::pair<const SummaryColumn*, const MetricDef*>> shown_columns(
    const std::vector<ScenarioSection>& sections) {
  std::vector<std::pair<const SummaryColumn*, const MetricDef*>> out;
  for (const SummaryColumn& c : kSummaryColumns) {
    const MetricDef* def = find_metric(c.key);
    if (!def) continue;
    bool shown = !std::string_view(c.key).starts_with("safety.");
    for (const ScenarioSection& s : sections) shown = shown || applies_to_section(*def, s);
    if (shown) out.emplace_back(&c, def);
  }
  return out;
}

bool any_filter(const std::vector<ScenarioSection>& sections) {
  for (const ScenarioSection& s : sections)
    if (s.scenario->control.safety.filter != SafetyFilter::none) return true;
  return false;
}

// A name may break after an underscore or a hyphen, so a narrow column holds a long name.
std::string breakable(const std::string& name) {
  std::string text = html_escape(name);
  for (const char* mark : {"_", "-"})
    for (size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + 6))
      text.insert(at + 1, "<wbr>");
  return text;
}

// The control a run ran with: its contender's patched one; the scenario's without contenders, or for a
// contender read from the user's own files (nullptr: polywall does not know its stages).
const ControlDef* run_control(const Scenario& sc, const RunResult& r) {
  if (!sc.named_contenders) return &sc.control;
  const Contender* c = find_contender(sc, r.contender);
  if (!c) return &sc.control;
  return c->simulated() ? &c->control : nullptr;
}

// Whether some run of the page runs with `pred` of its control true.
template <class Pred>
bool any_run(const std::vector<ScenarioSection>& sections, Pred pred) {
  for (const ScenarioSection& s : sections)
    for (const RunResult* r : s.runs)
      if (const ControlDef* c = run_control(*s.scenario, *r); c && pred(*c)) return true;
  return false;
}

// With contenders or past the paper's pair: a row per scenario and run, a column per metric, so six
// contenders of nine metrics stay as wide as nine columns rather than fifty-four. The scenario's cell spans
// its contenders' rows; each scenario is one row group. Law and filter are each contender's own.
std::string by_contender_table(const std::vector<ScenarioSection>& sections) {
  const bool laws =
      any_run(sections, [](const ControlDef& c) { return c.collision.law == CollisionLaw::mps; });
  const bool filters =
      any_run(sections, [](const ControlDef& c) { return c.safety.filter != SafetyFilter::none; });
  const auto columns = shown_columns(sections);
  std::string out = "<table class=\"summary by-run\">\n<thead>\n<tr><th scope=\"col\">scenario</th>";
  bool named = false;
  for (const ScenarioSection& s : sections) named = named || s.scenario->named_contenders;
  out += named ? "<th scope=\"col\">contender</th>" : "<th scope=\"col\">method</th>";
  if (laws) out += "<th scope=\"col\">robot–robot law</th>";
  if (filters) out += "<th scope=\"col\">safety filter</th>";
  for (const auto& [c, def] : columns)
    out += fmt::format("<th scope=\"col\">{}</th>", html_escape(c->heading));
  out += "</tr>\n</thead>\n";
  for (const auto& [i, family_start] : summary_rows(sections, laws || filters)) {
    const ScenarioSection& s = sections[i];
    out += family_start ? "<tbody class=\"family\">\n" : "<tbody>\n";
    for (size_t k = 0; k < s.runs.size(); ++k) {
      const RunResult& r = *s.runs[k];
      out += "<tr>";
      if (k == 0)
        out += fmt::format("<th scope=\"rowgroup\" rowspan=\"{}\"><a href=\"#{}\">{}</a><br>{}</th>",
                           s.runs.size(), html_escape(section_anchor(i)), html_escape(s.scenario->name),
                           thumbnails(s, section_anchor(i)));
      out += fmt::format("<th scope=\"row\" class=\"{}\">{}</th>", run_class(*s.scenario, r, k),
                         breakable(run_name(r)));
      const ControlDef* control = run_control(*s.scenario, r);
      if (laws)
        out += fmt::format("<td>{}</td>",
                           control ? html_escape(collision_label(control->collision)) : "its own");
      if (filters)
        out += fmt::format("<td>{}</td>", control ? safety_filter_name(control->safety.filter) : "its own");
      for (const auto& [c, def] : columns) out += cell(*def, &r, s.runs);
      out += "</tr>\n";
    }
    out += "</tbody>\n";
  }
  return out + "</table>\n";
}

// Without contenders: a row per scenario, each metric's methods in adjacent columns, as it always was.
std::string by_scenario_table(const std::vector<ScenarioSection>& sections) {
  // With the MPS pressure in the page, a column names each row's collision law.
  // With the safety filter in the page, likewise a column names each row's filter.
  const bool laws = any_mps(sections), filters = any_filter(sections);
  std::string head1 = "<tr><th scope=\"col\" rowspan=\"2\">scenario</th>", head2 = "<tr>";
  if (laws) head1 += "<th scope=\"col\" rowspan=\"2\">robot–robot law</th>";
  if (filters) head1 += "<th scope=\"col\" rowspan=\"2\">safety filter</th>";
  const auto columns = shown_columns(sections);
  const std::vector<std::string> runs = run_columns(sections);
  for (const auto& [c, def] : columns) {
    head1 +=
        fmt::format("<th scope=\"colgroup\" colspan=\"{}\">{}</th>", runs.size(), html_escape(c->heading));
    for (const std::string& run : runs)
      head2 += fmt::format("<th scope=\"col\" class=\"m-{}\">{}</th>", run, breakable(run));
  }
  std::string out =
      "<table class=\"summary\">\n<thead>\n" + head1 + "</tr>\n" + head2 + "</tr>\n</thead>\n<tbody>\n";
  for (const auto& [i, family_start] : summary_rows(sections, laws || filters)) {
    const ScenarioSection& s = sections[i];
    out += fmt::format("<tr{}><th scope=\"row\"><a href=\"#{}\">{}</a><br>{}</th>",
                       family_start ? " class=\"family\"" : "", html_escape(section_anchor(i)),
                       html_escape(s.scenario->name), thumbnails(s, section_anchor(i)));
    if (laws) out += fmt::format("<td>{}</td>", html_escape(collision_label(s.scenario->control.collision)));
    if (filters) out += fmt::format("<td>{}</td>", safety_filter_name(s.scenario->control.safety.filter));
    for (const auto& [c, def] : columns)
      for (const std::string& name : runs) out += cell(*def, run_of(s.runs, name), s.runs);
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

}  // namespace

std::string summary_table(const std::vector<ScenarioSection>& sections) {
  // A column per run and metric fits the page for the paper's pair; more runs take a row each.
  for (const ScenarioSection& s : sections)
    if (s.scenario->named_contenders || !paper_pair(s.runs)) return by_contender_table(sections);
  return by_scenario_table(sections);
}

std::string report_json(const std::vector<ScenarioSection>& sections) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < sections.size(); ++i) {
    const ScenarioSection& s = sections[i];
    nlohmann::ordered_json j;
    j["name"] = s.scenario->name;
    j["file"] = s.scenario->source;
    j["hash"] = s.scenario->hash;
    j["section"] = "index.html#" + section_anchor(i);
    if (s.scenario->named_contenders) {
      j["contenders"] = nlohmann::ordered_json::array();
      for (const RunResult* r : s.runs)
        j["contenders"].push_back({{"name", run_name(*r)}, {"method", method_name(r->method)}});
    }
    // Keyed by run name: the method's without contenders, as it always was.
    j["methods"] = nlohmann::ordered_json::object();
    for (const RunResult* r : s.runs) {
      nlohmann::ordered_json m;
      m["steps"] = r->steps;
      for (const MetricDef& def : metric_defs())
        m[std::string(def.key)] = value_json(metric_value(def, r->metrics));
      j["methods"][run_name(*r)] = m;
    }
    list.push_back(j);
  }
  return nlohmann::ordered_json{{"scenarios", list}}.dump(2) + "\n";
}

}  // namespace polywall::report
