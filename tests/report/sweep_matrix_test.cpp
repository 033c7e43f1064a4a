// The matrix of categorical studies: which run lands in which cell, what each cell says.
#include "report/sweep_matrix.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace polywall::report {
namespace {

using nlohmann::json;

const json kLaws = json::array({"gaussian", {{"law", "mps"}, {"solver", "distributed"}, {"rounds", 5}}});
const json kFilters = json::array({"none", {{"filter", "barrier"}}});

// One run's metrics: pair-steps, wall-steps, behind (negative: the column is empty), diverged.
struct Outcome {
  int pairs = 0, walls = 0, behind = 0;
  bool diverged = false;
};

// A sweep of studies named <scenario>-<method> over control.collision x control.safety, plus one numeric
// study the matrix must leave out; `outcome` gives each run's metrics from its study and cell.
SweepData make_sweep(const std::vector<std::pair<std::string, std::string>>& studies,
                     const std::function<Outcome(const std::string&, size_t, size_t)>& outcome) {
  json plan = {{"name", "safety"}, {"description", ""}, {"sweep_file", "/s.json"}};
  std::string csv =
      "index,study,method,run_id,status,control.collision,control.safety,methods.polygon_wall.k_w,"
      "robot_robot.min_distance,robot_robot.collision_pair_steps,robot_obstacle.min_distance,"
      "robot_obstacle.collision_robot_steps,detour.mean,tunable_parameters,behind.robots\n";
  int index = 0;
  auto row = [&](const std::string& study, const std::string& method, const json& values, const Outcome& o,
                 const std::string& axes_csv) {
    const std::string id = fmt::format("r{}", index);
    plan["runs"].push_back(
        {{"index", index}, {"study", study}, {"method", method}, {"values", values}, {"run_id", id}});
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},2,{}\n", index, study, method, id,
                       o.diverged ? "diverged" : "ok", axes_csv, o.diverged ? "" : "0.25",
                       o.diverged ? "" : std::to_string(o.pairs), o.diverged ? "" : "0.0973",
                       o.diverged ? "" : std::to_string(o.walls), o.diverged ? "" : "1.01",
                       o.behind < 0 || o.diverged ? "" : std::to_string(o.behind));
    ++index;
  };
  auto quoted = [](const json& v) {
    if (v.is_string()) return v.get<std::string>();
    std::string s = "\"";
    for (char c : v.dump()) s += c == '"' ? std::string("\"\"") : std::string(1, c);
    return s + "\"";
  };
  for (const auto& [scenario, method] : studies) {
    const std::string name = scenario + "-" + method;
    plan["studies"].push_back(
        {{"name", name},
         {"method", method},
         {"base", "/" + scenario + ".json"},
         {"scenario", scenario},
         {"axes",
          {{{"path", "control.collision"}, {"scale", "list"}, {"values", kLaws}, {"base_value", nullptr}},
           {{"path", "control.safety"}, {"scale", "list"}, {"values", kFilters}, {"base_value", nullptr}}}}});
    for (size_t law = 0; law < 2; ++law)
      for (size_t filter = 0; filter < 2; ++filter)
        row(name, method, {{"control.collision", kLaws[law]}, {"control.safety", kFilters[filter]}},
            outcome(name, law, filter), quoted(kLaws[law]) + "," + quoted(kFilters[filter]) + ",");
  }
  plan["studies"].push_back(
      {{"name", "gains"},
       {"method", "polygon_wall"},
       {"base", "/a.json"},
       {"scenario", "a"},
       {"axes", {{{"path", "methods.polygon_wall.k_w"}, {"scale", "list"}, {"values", {0.2, 0.4}}}}}});
  for (double k : {0.2, 0.4})
    row("gains", "polygon_wall", {{"methods.polygon_wall.k_w", k}}, Outcome{}, fmt::format(",,{}", k));
  return parse_sweep(plan.dump(), csv, "/sweeps/safety");
}

TEST(SweepMatrix, RowsAreScenariosColumnsMethodTimesEachAxis) {
  // Scenario b has no potential study: its cells there are missing.
  const SweepData d = make_sweep({{"a", "polygon_wall"}, {"a", "potential"}, {"b", "polygon_wall"}},
                                 [](const std::string& study, size_t law, size_t filter) {
                                   // A code per run, read back from the cell it lands in.
                                   return Outcome{static_cast<int>(10 * law + filter),
                                                  study == "b-polygon_wall", study == "a-potential" ? 7 : 0};
                                 });
  EXPECT_TRUE(categorical(d.studies[0]));
  EXPECT_FALSE(categorical(d.studies.back()));  // a numeric axis: the heat maps' study
  const std::vector<SweepMatrix> ms = sweep_matrices(d);
  ASSERT_EQ(ms.size(), 1u);
  const SweepMatrix& m = ms[0];
  EXPECT_EQ(m.axes, (std::vector<std::string>{"control.collision", "control.safety"}));
  EXPECT_EQ(m.labels[1], (std::vector<std::string>{"none", "filter barrier"}));
  EXPECT_EQ(m.groups, (std::vector<std::string>{"polygon_wall", "potential"}));
  EXPECT_EQ(m.group_methods, (std::vector<Method>{Method::polygon_wall, Method::potential}));
  EXPECT_FALSE(m.by_contender);
  EXPECT_EQ(m.scenarios, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(m.columns(), 8u);
  for (size_t method = 0; method < 2; ++method)
    for (size_t law = 0; law < 2; ++law)
      for (size_t filter = 0; filter < 2; ++filter) {
        const size_t c = method * 4 + law * 2 + filter;  // the last axis fastest
        ASSERT_NE(m.at(0, c), nullptr) << c;
        EXPECT_EQ(m.at(0, c)->study, method == 0 ? "a-polygon_wall" : "a-potential");
        EXPECT_EQ(m.at(0, c)->get(kColPairSteps), 10.0 * law + filter) << c;
        EXPECT_EQ(m.at(1, c) == nullptr, method == 1) << c;
      }
  EXPECT_EQ(cell_state(m.at(0, 0)), CellState::collision_free);  // 0 pairs, 0 walls, 0 behind
  EXPECT_EQ(cell_state(m.at(0, 1)), CellState::collided);        // 1 pair-step
  EXPECT_EQ(cell_state(m.at(0, 4)), CellState::stalled);         // 7 behind, no collision
  EXPECT_EQ(cell_state(m.at(0, 5)), CellState::collided_and_stalled);
  EXPECT_EQ(cell_state(m.at(1, 0)), CellState::collided);  // a wall-step
  EXPECT_EQ(cell_state(m.at(1, 4)), CellState::missing);
}

TEST(SweepMatrix, CellsSayWhatHappenedWithCounts) {
  const SweepData d = make_sweep({{"a", "polygon_wall"}}, [](const std::string&, size_t law, size_t filter) {
    if (law == 1 && filter == 1) return Outcome{0, 0, 0, true};
    return Outcome{law == 0 && filter == 0 ? 123456 : 0, law == 0 && filter == 0 ? 4100000 : 0,
                   law == 1 && filter == 0 ? 12 : 0};
  });
  const std::string html = sweep_matrix_html(sweep_matrices(d).at(0));
  EXPECT_NE(html.find("123k pair-steps"), std::string::npos) << html;
  EXPECT_NE(html.find("4.1M wall-steps"), std::string::npos);
  EXPECT_NE(html.find("stalled: 12 behind"), std::string::npos);
  EXPECT_NE(html.find("diverged"), std::string::npos);
  EXPECT_NE(html.find("pair 0.25, wall 0.097"), std::string::npos);
  // The footer: without a collision (law 0 filter 1, law 1 filter 0 stalled), and of those through (law 0
  // filter 1); one run per column.
  const std::string first = "<td class=\"num mx-edge\">0 of 1</td><td class=\"num\">1 of 1</td>";
  EXPECT_NE(
      html.find("collision-free</th>" + first + "<td class=\"num\">1 of 1</td><td class=\"num\">0 of 1"),
      std::string::npos)
      << html;
  EXPECT_NE(html.find("none behind</th>" + first + "<td class=\"num\">0 of 1</td><td class=\"num\">0 of 1"),
            std::string::npos);
  // Header levels: the method over both laws, each law over both filters.
  EXPECT_NE(html.find("colspan=\"4\" class=\"mx-edge m-polygon_wall\">polygon_wall"), std::string::npos);
  EXPECT_NE(html.find("colspan=\"2\" class=\"\">law mps, rounds 5, solver distributed"), std::string::npos);
}

TEST(SweepMatrix, WithoutTheBehindColumnNoCellIsStalled) {
  const SweepData d = make_sweep({{"a", "potential"}}, [](const std::string&, size_t, size_t) {
    return Outcome{0, 0, -1};
  });
  const SweepMatrix m = sweep_matrices(d).at(0);
  for (size_t c = 0; c < m.columns(); ++c) EXPECT_EQ(cell_state(m.at(0, c)), CellState::collision_free);
}

// Two methods and four axes of two labels are 32 columns, too wide for a page: a table per method, then
// per label of the last axis, 8 columns each, each cell the run of the wide matrix in that place.
TEST(SweepMatrix, AWideMatrixIsDrawnAsATablePerMethodThenPerLabelOfItsLastAxis) {
  SweepMatrix m;
  m.axes = {"control.collision", "control.safety", "control.guidance", "control.liveness"};
  m.labels = {{"gaussian", "mps"}, {"none", "barrier"}, {"straight", "harmonic"}, {"none", "{}"}};
  m.groups = {"polygon_wall", "potential"};
  m.group_methods = {Method::polygon_wall, Method::potential};
  m.scenarios = {"a", "b"};
  std::vector<SweepRow> rows(m.scenarios.size() * m.columns());
  for (size_t k = 0; k < rows.size(); ++k) m.cells.push_back(&rows[k]);
  ASSERT_EQ(m.columns(), 32u);
  const std::vector<SweepMatrix> slices = readable_slices(m);
  ASSERT_EQ(slices.size(), 4u);
  for (size_t method = 0; method < 2; ++method)
    for (size_t l = 0; l < 2; ++l) {
      const SweepMatrix& s = slices[method * 2 + l];
      EXPECT_EQ(s.slice, m.groups[method] + ", control.liveness = " + m.labels[3][l]);
      EXPECT_EQ(s.groups, std::vector<std::string>{m.groups[method]});
      EXPECT_EQ(s.group_methods, std::vector<Method>{m.group_methods[method]});
      EXPECT_EQ(s.axes.size(), 3u);
      ASSERT_EQ(s.columns(), kMatrixColumns);
      for (size_t r = 0; r < 2; ++r)
        for (size_t c = 0; c < s.columns(); ++c)
          EXPECT_EQ(s.at(r, c), m.at(r, method * 16 + 2 * c + l)) << method << l << r << c;
    }
  SweepMatrix narrow = slices[0];
  narrow.slice.clear();
  EXPECT_EQ(readable_slices(narrow).size(), 1u);  // 8 columns fit: itself
}

}  // namespace
}  // namespace polywall::report
