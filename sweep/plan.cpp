#include "sweep/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "scenario/scenario_paths.h"
#include "sim/run.h"
#include "sweep/study_contenders.h"

namespace polywall::sweep {

namespace {

using nlohmann::json;

// FNV-1a, 64 bits: enough for the runs of any sweep, and the same on every machine.
unsigned long long fnv1a(std::string_view bytes, unsigned long long h = 1469598103934665603ull) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A contender named otherwise than its method is in the digest too: its run's metrics.json names it
// (store/run_files.h), so its folder is its own. A method's run, and a contender named after its method,
// digest as before contenders.
std::uint64_t digest(const std::string& canonical, Method method, const std::string& contender) {
  std::string head = std::string(method_name(method)) + "\n";
  if (renamed(contender, method)) head += "contender " + contender + "\n";
  return fnv1a(canonical, fnv1a(head));
}

std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The message of a scenario that does not validate, with what made it: the study, the axis whose path
// the scenario's message names (or every axis value when it names none), and the value.
std::string describe_failure(const SweepDef& def, const Study& st, const std::vector<json>& values,
                             const std::string& scenario_message) {
  std::vector<std::string> parts;
  for (size_t a = 0; a < st.axes.size(); ++a)
    if (scenario_message.find(": " + st.axes[a].path) != std::string::npos)
      parts.push_back(fmt::format("axis {} = {}", st.axes[a].path, value_text(values[a])));
  if (parts.empty())
    for (size_t a = 0; a < st.axes.size(); ++a)
      parts.push_back(fmt::format("{} = {}", st.axes[a].path, value_text(values[a])));
  const std::string contender = st.contender.empty() ? "" : fmt::format(" (contender \"{}\")", st.contender);
  return fmt::format("{}: study \"{}\"{}, {}: {}", def.file, st.name, contender, fmt::join(parts, ", "),
                     scenario_message);
}

// The study's base (or its run's contender alone) with the axis values set; only the run's method kept.
json resolve_json(const SweepDef& def, const Study& st, const std::vector<json>& values) {
  const StudyContender* contender = run_contender(st, values);
  const Method method = contender ? contender->method : st.method;
  json resolved = contender ? contender->scenario : st.base;
  // A study of a method runs the base's own control: the base's contenders are not its runs.
  resolved.erase("contenders");
  for (size_t a = 0; a < st.axes.size(); ++a) {
    if (static_cast<int>(a) == st.contender_axis) continue;
    try {
      set_json_path(resolved, st.axes[a].path, values[a], PathMode::new_last_key);
    } catch (const JsonPathError& e) {
      throw ScenarioError(fmt::format("{}: study \"{}\", axis {}: in {}: {}", def.file, st.name,
                                      st.axes[a].path, st.base_file, e.what()));
    }
  }
  // Only the study's method runs, so only its parameters belong to the run (and to its id); its margin
  // past the obstacles stays the base's, so a run counts `behind` as `polywall run` does.
  if (!keep_only_method(resolved, method))
    throw ScenarioError(fmt::format("{}: study \"{}\": {} defines no methods.{} parameters", def.file,
                                    st.name, st.base_file, method_name(method)));
  return resolved;
}

// Resolves, validates and hashes one run; the canonical text is both what is validated and what is hashed.
std::uint64_t check_run(const SweepDef& def, const Study& st, const std::vector<json>& values,
                        Scenario* scenario, json* resolved_out) {
  json resolved = resolve_json(def, st, values);
  // nlohmann::json keeps object keys sorted, so dump() is canonical whatever the files' order and spacing.
  const std::string canonical = resolved.dump();
  try {
    Scenario sc = parse_scenario(canonical, st.base_file);
    if (scenario) *scenario = std::move(sc);
  } catch (const ScenarioError& e) {
    throw ScenarioError(describe_failure(def, st, values, e.what()));
  }
  if (resolved_out) *resolved_out = std::move(resolved);
  return digest(canonical, run_method(st, values), run_contender_name(st, values));
}

// The axes' digits of offset `k` in a study, the last axis fastest.
void digits_of(const Study& st, size_t k, std::vector<size_t>& digit) {
  digit.assign(st.axes.size(), 0);
  for (size_t a = st.axes.size(); a-- > 0;) {
    digit[a] = k % st.axes[a].values.size();
    k /= st.axes[a].values.size();
  }
}

// Plans runs in chunks taken in order by several threads. A failing run stops the chunks after it;
// every chunk before it is still checked, so the error reported is the first in plan order.
class Planner {
 public:
  Planner(const SweepDef& def, Plan& plan) : def_(def), plan_(plan) {}

  void run(int threads) {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back([this] { work(); });
    work();
    for (auto& t : pool) t.join();
    if (failed_at_ != kNone) throw ScenarioError(message_);
  }

 private:
  static constexpr size_t kChunk = 2048;
  static constexpr size_t kNone = static_cast<size_t>(-1);

  void work() {
    std::vector<size_t> digit;
    std::vector<json> values;
    for (size_t begin; (begin = next_.fetch_add(kChunk)) < plan_.size() && begin < failed_at_.load();) {
      const size_t end = std::min(plan_.size(), begin + kChunk);
      int s = study_of(plan_, begin);
      digits_of(def_.studies[s], begin - plan_.study_begin[s], digit);
      for (size_t i = begin; i < end; ++i) {
        if (i == plan_.study_begin[s + 1]) digits_of(def_.studies[++s], 0, digit);
        const Study& st = def_.studies[s];
        values.resize(st.axes.size());
        for (size_t a = 0; a < st.axes.size(); ++a) values[a] = st.axes[a].values[digit[a]];
        try {
          plan_.ids[i] = check_run(def_, st, values, nullptr, nullptr);
        } catch (const ScenarioError& e) {
          std::lock_guard lock(mu_);
          if (i < failed_at_) failed_at_ = i, message_ = e.what();
          return;
        }
        for (size_t a = st.axes.size(); a-- > 0;) {
          if (++digit[a] < st.axes[a].values.size()) break;
          digit[a] = 0;
        }
      }
    }
  }

  const SweepDef& def_;
  Plan& plan_;
  std::atomic<size_t> next_{0};
  std::atomic<size_t> failed_at_{kNone};
  std::mutex mu_;
  std::string message_;
};

}  // namespace

std::string run_id_text(std::uint64_t id) { return fmt::format("{:016x}", id); }

std::string run_id(const json& resolved, Method method, const std::string& contender) {
  return run_id_text(digest(resolved.dump(), method, contender));
}

int study_of(const Plan& plan, size_t index) {
  return static_cast<int>(std::upper_bound(plan.study_begin.begin(), plan.study_begin.end(), index) -
                          plan.study_begin.begin()) -
         1;
}

std::vector<json> axis_values(const Study& st, size_t offset) {
  std::vector<size_t> digit;
  digits_of(st, offset, digit);
  std::vector<json> values;
  for (size_t a = 0; a < st.axes.size(); ++a) values.push_back(st.axes[a].values[digit[a]]);
  return values;
}

Plan make_plan(const SweepDef& def, int threads) {
  Plan plan;
  size_t total = 0;
  for (const Study& st : def.studies) {
    plan.study_begin.push_back(total);
    size_t runs = 1;
    // A study of one contender names it in the contender column, as a contender axis does.
    if (!st.contender.empty() && std::find(plan.axis_columns.begin(), plan.axis_columns.end(),
                                           kContenderAxis) == plan.axis_columns.end())
      plan.axis_columns.emplace_back(kContenderAxis);
    for (const Axis& a : st.axes) {
      runs *= a.values.size();
      if (std::find(plan.axis_columns.begin(), plan.axis_columns.end(), a.path) == plan.axis_columns.end())
        plan.axis_columns.push_back(a.path);
    }
    total += runs;
  }
  plan.study_begin.push_back(total);
  plan.ids.resize(total);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<size_t>(threads, (total + 2047) / 2048));
  Planner(def, plan).run(std::max(1, threads));
  return plan;
}

PlannedRun planned_run(const SweepDef& def, const Plan& plan, size_t index) {
  PlannedRun run;
  run.index = static_cast<int>(index);
  run.study = study_of(plan, index);
  const Study& st = def.studies[run.study];
  run.values = axis_values(st, index - plan.study_begin[run.study]);
  run.method = run_method(st, run.values);
  run.contender = run_contender_name(st, run.values);
  const std::uint64_t id = check_run(def, st, run.values, &run.scenario, &run.resolved);
  run.run_id = run_id_text(id);
  return run;
}

}  // namespace polywall::sweep
