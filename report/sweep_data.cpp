#include "report/sweep_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "scenario/names.h"
#include "scenario/text.h"

namespace polywall::report {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_whole(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw SweepDataError(
        fmt::format("{}: missing (is this a folder written by polywall sweep?)", path.string()));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) throw SweepDataError(fmt::format("{}: unreadable", path.string()));
  return s.str();
}

// plan.json, read with the file and the JSON path of every value in its messages.
class PlanReader {
 public:
  explicit PlanReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SweepDataError(fmt::format("{}: {}: {}", file_, where, what));
  }
  const json& member(const json& obj, const std::string& where, const char* key) const {
    if (!obj.is_object()) fail(where, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(where, fmt::format("missing \"{}\"", key));
    return *it;
  }
  std::string text(const json& obj, const std::string& where, const char* key, bool empty_ok = false) const {
    const json& v = member(obj, where, key);
    if (!v.is_string() || (!empty_ok && v.get_ref<const std::string&>().empty()))
      fail(join(where, key), empty_ok ? "expected a string" : "expected a non-empty string");
    return v.get<std::string>();
  }
  double number(const json& v, const std::string& where) const {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(where, "expected a finite number");
    return v.get<double>();
  }
  const json& array(const json& obj, const std::string& where, const char* key) const {
    const json& v = member(obj, where, key);
    if (!v.is_array() || v.empty()) fail(join(where, key), "expected a non-empty list");
    return v;
  }
  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  std::string file_;
};

// A list value that is not a number, in a few words: a string as it is, an object as "key value" pairs
// ({"law": "mps", "solver": "central"} is "law mps, solver central"), anything else as compact JSON.
std::string value_label(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_object() || v.empty()) return v.dump();  // {}: a stage's recommended law, as the file says it
  std::string out;
  for (const auto& [key, value] : v.items())
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", key,
                       value.is_string() ? value.get<std::string>() : value.dump());
  return out;
}

SweepAxis read_axis(const PlanReader& r, const json& j, const std::string& at) {
  SweepAxis a;
  a.path = r.text(j, at, "path");
  const std::string scale = r.text(j, at, "scale");
  if (scale == "linear")
    a.scale = AxisScale::linear;
  else if (scale == "log")
    a.scale = AxisScale::log;
  else if (scale == "list")
    a.scale = AxisScale::list;
  else
    r.fail(at + ".scale", fmt::format("expected \"linear\", \"log\" or \"list\", got \"{}\"", scale));
  const json& values = r.array(j, at, "values");
  const bool numbers = std::all_of(values.begin(), values.end(), [](const json& v) { return v.is_number(); });
  if (!numbers && a.scale != AxisScale::list)
    r.fail(at + ".values", "expected numbers on a linear or log axis");
  for (size_t i = 0; i < values.size(); ++i) {
    if (numbers) {
      a.values.push_back(r.number(values[i], fmt::format("{}.values[{}]", at, i)));
      continue;
    }
    a.values.push_back(static_cast<double>(i));  // a list of objects or names: by position
    a.labels.push_back(value_label(values[i]));
    a.raw.push_back(values[i]);
  }
  // A labelled axis has no number to place its base at.
  if (auto it = j.find("base_value"); numbers && it != j.end() && !it->is_null() && it->is_number())
    a.base_value = r.number(*it, at + ".base_value");
  return a;
}

SweepStudy read_study(const PlanReader& r, const json& j, const std::string& at) {
  SweepStudy s;
  s.name = r.text(j, at, "name");
  const auto read_method = [&](const json& obj, const std::string& where) {
    const std::string method = r.text(obj, where, "method");
    const auto m = parse_method(method);
    if (!m)
      r.fail(PlanReader::join(where, "method"),
             fmt::format("expected {}, got \"{}\"", method_choices(), method));
    return *m;
  };
  // A contender axis's study lists its contenders, each with its method; any other study has one method.
  if (j.contains("contenders")) {
    const json& list = r.array(j, at, "contenders");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = fmt::format("{}.contenders[{}]", at, i);
      s.contenders.emplace_back(r.text(list[i], where, "name"), read_method(list[i], where));
    }
    s.method = s.contenders.front().second;
  } else {
    s.method = read_method(j, at);
  }
  if (j.contains("contender")) s.contender = r.text(j, at, "contender");
  s.base = r.text(j, at, "base");
  s.scenario = r.text(j, at, "scenario");
  const json& axes = r.array(j, at, "axes");
  std::set<std::string> paths;
  for (size_t i = 0; i < axes.size(); ++i) {
    const std::string where = fmt::format("{}.axes[{}]", at, i);
    s.axes.push_back(read_axis(r, axes[i], where));
    if (!paths.insert(s.axes.back().path).second)
      r.fail(where + ".path", fmt::format("\"{}\" is an axis of this study twice", s.axes.back().path));
  }
  return s;
}

// The run's place in its study's grid, from its axis values.
std::vector<size_t> read_cell(const PlanReader& r, const SweepStudy& s, const json& values,
                              const std::string& at) {
  if (!values.is_object()) r.fail(at, "expected an object of axis values");
  std::vector<size_t> cell;
  for (const SweepAxis& a : s.axes) {
    auto it = values.find(a.path);
    if (it == values.end()) r.fail(at, fmt::format("no value for the axis \"{}\"", a.path));
    size_t k = 0;
    if (!a.labels.empty()) {
      while (k < a.raw.size() && a.raw[k] != *it) ++k;
      if (k == a.raw.size())
        r.fail(at + "." + a.path, fmt::format("{} is not one of the axis's values", it->dump()));
      cell.push_back(k);
      continue;
    }
    const double v = r.number(*it, at + "." + a.path);
    while (k < a.values.size() && a.values[k] != v) ++k;
    if (k == a.values.size()) r.fail(at + "." + a.path, fmt::format("{} is not one of the axis's values", v));
    cell.push_back(k);
  }
  if (values.size() != s.axes.size()) r.fail(at, "holds values for paths that are not axes of its study");
  return cell;
}

SweepData read_plan(const std::string& text, const std::string& file) {
  const PlanReader r(file);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw SweepDataError(fmt::format("{}: not JSON ({})", file, e.what()));
  }
  if (!j.is_object()) r.fail("(top level)", "expected an object");
  SweepData d;
  d.name = r.text(j, "", "name");
  if (j.contains("description")) d.description = r.text(j, "", "description", true);
  const json& studies = r.array(j, "", "studies");
  std::map<std::string, size_t> by_name;
  for (size_t i = 0; i < studies.size(); ++i) {
    const std::string at = fmt::format("studies[{}]", i);
    d.studies.push_back(read_study(r, studies[i], at));
    if (!by_name.emplace(d.studies.back().name, i).second)
      r.fail(at + ".name", fmt::format("a second study named \"{}\"", d.studies.back().name));
  }
  const json& runs = r.array(j, "", "runs");
  std::vector<std::set<std::vector<size_t>>> seen(d.studies.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string at = fmt::format("runs[{}]", i);
    const json& run = runs[i];
    const json& index = r.member(run, at, "index");
    if (!index.is_number_integer() || index.get<long long>() != static_cast<long long>(i))
      r.fail(at + ".index", fmt::format("expected {} (runs are listed in index order)", i));
    SweepRow row;
    row.index = static_cast<int>(i);
    row.study = r.text(run, at, "study");
    auto s = by_name.find(row.study);
    if (s == by_name.end()) {
      std::vector<std::string> names;
      for (const SweepStudy& st : d.studies) names.push_back(st.name);
      const std::string near = nearest_word(row.study, names);
      r.fail(at + ".study", fmt::format("no study named \"{}\"{}", row.study,
                                        near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
    }
    const SweepStudy& study = d.studies[s->second];
    row.run_id = r.text(run, at, "run_id");
    row.cell = read_cell(r, study, r.member(run, at, "values"), at + ".values");
    // A run of a contender axis takes its contender's method; any other run its study's.
    row.method = study.method;
    row.contender = study.contender;
    if (!study.contenders.empty()) {
      const std::string name = r.text(r.member(run, at, "values"), at + ".values", kContenderAxisPath);
      auto c = std::find_if(study.contenders.begin(), study.contenders.end(),
                            [&](const auto& x) { return x.first == name; });
      if (c == study.contenders.end())
        r.fail(at + ".values.contender",
               fmt::format("\"{}\" is not a contender of study \"{}\"", name, study.name));
      row.method = c->second;
      row.contender = name;
    }
    if (r.text(run, at, "method") != method_name(row.method))
      r.fail(at + ".method", fmt::format("expected \"{}\", the method of {} \"{}\"", method_name(row.method),
                                         row.contender.empty() ? "study" : "contender",
                                         row.contender.empty() ? study.name : row.contender));
    if (!seen[s->second].insert(row.cell).second)
      r.fail(at + ".values", fmt::format("a second run of study \"{}\" at the same axis values", study.name));
    d.rows.push_back(std::move(row));
  }
  for (size_t i = 0; i < d.studies.size(); ++i)
    if (seen[i].size() != d.studies[i].runs())
      r.fail("runs", fmt::format("study \"{}\" has {} runs; its axes make {}", d.studies[i].name,
                                 seen[i].size(), d.studies[i].runs()));
  return d;
}

// One CSV record's fields (RFC 4180: a field in double quotes may hold commas and "" for a quote).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// A numeric cell: empty is NaN, anything else must be a whole finite number.
bool parse_cell(const std::string& s, double& out) {
  if (s.empty()) return out = kNaN, true;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

void read_results(const std::string& text, const std::string& file, SweepData& d) {
  auto fail = [&](size_t line, const std::string& what) {
    throw SweepDataError(fmt::format("{}: line {}: {}", file, line, what));
  };
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  size_t line_no = 0, row = 0;
  std::set<std::string> labelled = {kContenderAxisPath};  // columns whose values are not numbers
  for (const SweepStudy& st : d.studies)
    for (const SweepAxis& a : st.axes)
      if (!a.labels.empty()) labelled.insert(a.path);
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> f = split_csv(line);
    if (header.empty()) {
      static const std::vector<std::string> fixed = {"index", "study", "method", "run_id", "status"};
      if (f.size() < fixed.size() || !std::equal(fixed.begin(), fixed.end(), f.begin()))
        fail(line_no, "the header must begin index,study,method,run_id,status");
      if (std::set<std::string>(f.begin(), f.end()).size() != f.size())
        fail(line_no, "a column name repeats");
      header = std::move(f);
      continue;
    }
    if (f.size() != header.size())
      fail(line_no, fmt::format("{} fields; the header has {}", f.size(), header.size()));
    if (row >= d.rows.size()) fail(line_no, fmt::format("more rows than plan.json's {} runs", d.rows.size()));
    SweepRow& r = d.rows[row++];
    if (f[0] != std::to_string(r.index) || f[1] != r.study || f[2] != method_name(r.method) ||
        f[3] != r.run_id)
      fail(line_no, fmt::format("expected run {} (study \"{}\", {}, id {}) as in plan.json, got {},{},{},{}",
                                r.index, r.study, method_name(r.method), r.run_id, f[0], f[1], f[2], f[3]));
    if (f[4] != "ok" && f[4] != "diverged")
      fail(line_no, fmt::format("status \"{}\": expected \"ok\" or \"diverged\"", f[4]));
    r.diverged = f[4] == "diverged";
    for (size_t c = 5; c < f.size(); ++c) {
      double v = 0;
      // A labelled axis's column holds names or JSON objects; plan.json gives the run's value.
      if (labelled.count(header[c]) && !parse_cell(f[c], v)) continue;
      if (!parse_cell(f[c], v))
        fail(line_no, fmt::format("column {}: \"{}\" is not a number", header[c], f[c]));
      r.cols[header[c]] = v;
    }
  }
  if (header.empty())
    throw SweepDataError(fmt::format("{}: empty; expected a header and a row per run", file));
  if (row < d.rows.size())
    throw SweepDataError(
        fmt::format("{}: {} rows for plan.json's {} runs; is the sweep finished? "
                    "(polywall sweep --merge writes it once every run is done)",
                    file, row, d.rows.size()));
  const std::vector<std::string> columns(header.begin() + 5, header.end());
  auto require = [&](const std::string& col) {
    if (std::find(columns.begin(), columns.end(), col) != columns.end()) return;
    const std::string near = nearest_word(col, columns);
    throw SweepDataError(fmt::format("{}: no column \"{}\"{}", file, col,
                                     near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
  };
  for (const char* col : {kColMinPair, kColPairSteps, kColMinWall, kColWallSteps, kColDetourMean})
    require(col);
  for (const SweepStudy& s : d.studies)
    for (const SweepAxis& a : s.axes) require(a.path);
}

}  // namespace

std::string SweepStudy::label() const {
  if (!contender.empty()) return contender;
  return contenders.empty() ? std::string(method_name(method)) : std::string("contenders");
}

size_t SweepStudy::runs() const {
  size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

double SweepRow::get(const std::string& column) const {
  auto it = cols.find(column);
  return it == cols.end() ? kNaN : it->second;
}

SweepData parse_sweep(const std::string& plan_json, const std::string& results_csv, const std::string& dir) {
  const std::filesystem::path d(dir);
  SweepData data = read_plan(plan_json, (d / "plan.json").string());
  data.dir = dir;
  read_results(results_csv, (d / "results.csv").string(), data);
  return data;
}

SweepData load_sweep(const std::string& dir) {
  const std::filesystem::path d(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(d, ec)) throw SweepDataError(fmt::format("{}: no such folder", dir));
  return parse_sweep(read_whole(d / "plan.json"), read_whole(d / "results.csv"), dir);
}

std::string axis_value_text(const SweepAxis& axis, size_t index, int digits) {
  return axis.labels.empty() ? format_number(axis.values[index], digits) : axis.labels[index];
}

}  // namespace polywall::report
