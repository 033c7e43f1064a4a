#include "report/player_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>

#include "render/render.h"
#include "report/html_text.h"

namespace polywall::report {
namespace {

// Base64 holds 3 bytes in 4 characters.
std::size_t base64_size(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

// Room for everything but the arrays: names, obstacles, the view.
constexpr std::size_t kFixedBytes = 64 * 1024;
constexpr double kInt16Span = 65534.0;  // values in -32767 .. 32767

// A script's text with "</" broken, so no string in it can close the <script> that inlines it.
std::string script_safe(std::string js) {
  for (size_t p = js.find("</"); p != std::string::npos; p = js.find("</", p + 3)) js.replace(p, 2, "<\\/");
  return js;
}

nlohmann::json obstacles_json(const Scenario& sc) {
  nlohmann::json out = nlohmann::json::array();
  for (const Obstacle& o : sc.obstacles) {
    if (o.type == ObstacleType::circle) {
      out.push_back({{"circle", {o.center.x(), o.center.y(), o.radius}}});
      continue;
    }
    nlohmann::json v = nlohmann::json::array();
    for (const auto& p : o.vertices) v.push_back({p.x(), p.y()});
    out.push_back({{"polygon", v}});
  }
  return out;
}

PlayerData build(const PlayerInput& in, int every, int frames) {
  const Scenario& sc = *in.scenario;
  const int n = in.variants.front().second->robots();
  // One quantum for both axes and every variant: the largest extent over 65534 steps of int16.
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[2] = {inf, inf}, hi[2] = {-inf, -inf};
  for (const auto& [label, run] : in.variants)
    for (int f = 0; f < frames; ++f) {
      auto p = run->positions_at(f * every);
      for (int a = 0; a < 2; ++a) {
        lo[a] = std::min(lo[a], p.row(a).minCoeff());
        hi[a] = std::max(hi[a], p.row(a).maxCoeff());
      }
    }
  const double origin[2] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2};
  const double quantum = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-9}) / kInt16Span;

  nlohmann::json d;
  d["name"] = in.name;
  d["element"] = in.element;
  d["robots"] = n;
  d["radius"] = sc.swarm.robot_radius;
  d["steps"] = (frames - 1) * every;
  d["every"] = every;
  d["frames"] = frames;
  d["quantum"] = quantum;
  d["origin"] = {origin[0], origin[1]};
  d["obstacles"] = obstacles_json(sc);
  // The renderer's views, so the player opens on what the images show and zooms where they zoom.
  std::vector<const RunResult*> runs;
  for (const auto& v : in.variants) runs.push_back(v.second);
  const render::WorldBox view = render::default_view(sc, runs);
  d["view"] = {view.x0, view.y0, view.x1, view.y1};
  if (auto z = render::obstacle_region(sc)) d["zoom"] = {z->x0, z->y0, z->x1, z->y1};
  std::vector<int> tracked;
  for (int id : sc.tracked)
    if (id >= 1 && id <= n) tracked.push_back(id);
  d["tracked"] = tracked;
  // Every mode some variant holds (the page lists them in the order of the data's keys).
  std::vector<std::string> modes;
  for (const auto& v : in.variants)
    for (const auto& field : colour_fields(*v.second))
      if (std::find(modes.begin(), modes.end(), field.first) == modes.end()) modes.push_back(field.first);

  std::string bytes(static_cast<size_t>(frames) * n * 4, '\0');
  for (const auto& [label, run] : in.variants) {
    for (int f = 0; f < frames; ++f) {
      auto p = run->positions_at(f * every);
      for (int i = 0; i < n; ++i)
        for (int a = 0; a < 2; ++a) {
          const double q = std::clamp(std::round((p(a, i) - origin[a]) / quantum), -32767.0, 32767.0);
          const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(q));
          const size_t k = (static_cast<size_t>(f) * n + i) * 4 + a * 2;  // little-endian, as JS reads it
          bytes[k] = static_cast<char>(v & 0xff);
          bytes[k + 1] = static_cast<char>(v >> 8);
        }
    }
    d["variants"].push_back({{"name", label}, {"positions", base64(bytes)}});
  }
  // Each colour mode: every robot's value per kept frame as a byte, 0 .. 255 for 0 .. the largest value
  // of any variant; null for a variant that does not hold it (the player draws it plain, and says so).
  for (const std::string& mode : modes) {
    std::vector<const Eigen::MatrixXd*> per_variant(in.variants.size(), nullptr);
    double top = 0;
    for (size_t k = 0; k < in.variants.size(); ++k)
      for (const auto& [name, m] : colour_fields(*in.variants[k].second))
        if (name == mode) {
          per_variant[k] = m;
          for (int f = 0; f < frames; ++f)
            top = std::max(top, m->col(f * every / in.variants[k].second->save_every).maxCoeff());
        }
    if (mode == "deadlock") top = 1;  // one scale, deadlocked or not, as polywall render's
    nlohmann::json values = nlohmann::json::array();
    std::string b(static_cast<size_t>(frames) * n, '\0');
    for (size_t v = 0; v < per_variant.size(); ++v) {
      if (!per_variant[v]) {
        values.push_back(nullptr);
        continue;
      }
      const int save_every = in.variants[v].second->save_every;
      for (int f = 0; f < frames; ++f)
        for (int i = 0; i < n; ++i) {
          const double x = top > 0 ? (*per_variant[v])(i, f * every / save_every) / top : 0.0;
          b[static_cast<size_t>(f) * n + i] = static_cast<char>(std::clamp(std::lround(x * 255), 0L, 255L));
        }
      values.push_back(base64(b));
    }
    d["colours"][mode] = {{"max", top}, {"values", values}};
  }
  PlayerData out;
  out.every = every;
  out.quantum = quantum;
  out.frames = frames;
  out.js = "// polywall report player data: " + in.name +
           "\n(window.polywall = window.polywall || {}).data = window.polywall.data || [];\n"
           "window.polywall.data.push(" +
           d.dump() + ");\n";
  return out;
}

}  // namespace

std::vector<std::pair<std::string, const Eigen::MatrixXd*>> colour_fields(const RunResult& run) {
  std::vector<std::pair<std::string, const Eigen::MatrixXd*>> out;
  if (run.pressure.cols() == run.frames() && run.pressure.rows() == run.robots() && run.frames() > 0)
    out.emplace_back("pressure", &run.pressure);
  if (run.correction.cols() == run.frames() && run.correction.rows() == run.robots() && run.frames() > 0)
    out.emplace_back("correction", &run.correction);
  if (run.deadlock.cols() == run.frames() && run.deadlock.rows() == run.robots() && run.frames() > 0)
    out.emplace_back("deadlock", &run.deadlock);
  return out;
}

int player_stride(int steps, int save_every, std::size_t bytes_per_frame, std::size_t fixed,
                  std::size_t budget) {
  const int step = std::max(save_every, 1);
  for (int every = step; every < steps; every += step) {
    const std::size_t frames = static_cast<std::size_t>(steps / every) + 1;
    if (frames * bytes_per_frame + fixed <= budget) return every;
  }
  return std::max(steps / step * step, step);
}

PlayerData player_data(const PlayerInput& in) {
  if (in.variants.empty()) throw InputError(in.name + ": a player needs at least one variant");
  int steps = std::numeric_limits<int>::max(), save_every = 1;
  for (const auto& [label, run] : in.variants) {
    if (run->trajectory.empty())
      throw InputError(fmt::format("{} {}: the run kept no trajectory to play", in.name, label));
    steps = std::min(steps, (run->frames() - 1) * run->save_every);
    save_every = std::lcm(save_every, run->save_every);  // S keeps a frame of every variant
  }
  const auto& front = *in.variants.front().second;
  const size_t n = static_cast<size_t>(front.robots()), v = in.variants.size();
  // Each variant's positions, and a byte a robot for each colour quantity it holds (build() gives the
  // others null).
  size_t per_frame = v * base64_size(n * 4);
  for (const auto& [label, run] : in.variants) per_frame += colour_fields(*run).size() * base64_size(n);
  int every = player_stride(steps, save_every, per_frame, kFixedBytes, in.budget);
  PlayerData out = build(in, every, steps / every + 1);
  // The estimate leaves room for the rest; should a scenario's obstacles outgrow it, S grows again.
  while (out.js.size() > in.budget && every < steps) {
    every += save_every;
    out = build(in, every, steps / every + 1);
  }
  return out;
}

namespace {
std::string src_from(PageAt page, const std::string& name) {
  return page == PageAt::top ? AssetStore::href(name) : name;
}
}  // namespace

std::string add_player(AssetStore& store, const std::string& stem, const PlayerInput& in, PageAt page) {
  const PlayerData d = player_data(in);
  const std::string name = stem + "-player.js";
  store.add(name, d.js, "text/javascript");
  const std::string script = store.inline_images() ? "<script>" + script_safe(d.js) + "</script>\n"
                                                   : fmt::format("<script src=\"{}\"></script>\n",
                                                                 html_escape(src_from(page, name)));
  std::string labels;
  for (const auto& v : in.variants) labels += (labels.empty() ? "" : ", ") + v.first;
  return fmt::format(
      "<div class=\"pw-player\" id=\"{}\"></div>\n{}"
      "<p class=\"pw-about\">{}, in sync. Play, scrub, zoom with the wheel, pan by dragging; hover a robot "
      "for "
      "its closest neighbour and wall; click to pin it and draw its path. Positions every <strong>S = {} "
      "steps</strong> ({} frames), as int16 with 1 unit = {} world units; data {} MB of the {} MB "
      "budget.</p>\n",
      html_escape(in.element), script, html_escape(labels), d.every, d.frames, format_number(d.quantum, 3),
      format_number(static_cast<double>(d.js.size()) / 1e6, 3), format_number(in.budget / 1e6, 3));
}

std::string player_script(AssetStore& store, bool needed, PageAt page) {
  if (!needed) return "";
  store.add("player.js", kPlayerJs, "text/javascript");
  if (store.inline_images()) return "<script>" + script_safe(kPlayerJs) + "</script>\n";
  return fmt::format("<script src=\"{}\"></script>\n", src_from(page, "player.js"));
}

}  // namespace polywall::report
