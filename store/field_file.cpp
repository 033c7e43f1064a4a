// DIR/field.npy and DIR/field.json (store/field_file.h).
#include "store/field_file.h"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenario/error.h"
#include "store/npy.h"
#include "store/output_file.h"

namespace polywall::store {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kChannels = 6;  // phi, dir_x, dir_y, weight, wall, held

std::string npy_path(const std::string& dir) { return dir + "/field.npy"; }
std::string json_path(const std::string& dir) { return dir + "/field.json"; }

}  // namespace

std::shared_ptr<const NavigationField> find_field(const std::string& dir, const Scenario& sc) {
  if (!fs::exists(json_path(dir)) || !fs::exists(npy_path(dir))) return nullptr;
  json m;
  try {
    std::ifstream in(json_path(dir));
    m = json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(
        fmt::format("{}: unreadable ({}); delete it to solve the field again", json_path(dir), e.what()));
  }
  if (!m.is_object() || !m.value("scenario_hash", json()).is_string())
    throw InputError(
        fmt::format("{}: not a polywall field.json (no scenario_hash); delete it to solve the "
                    "field again",
                    json_path(dir)));
  if (m["scenario_hash"].get<std::string>() != sc.hash) return nullptr;
  auto f = std::make_shared<NavigationField>();
  try {
    f->x0 = m.at("x0").get<double>();
    f->y0 = m.at("y0").get<double>();
    f->h = m.at("h").get<double>();
    f->nx = m.at("nx").get<int>();
    f->ny = m.at("ny").get<int>();
    f->unknowns = m.at("unknowns").get<long long>();
    f->solve_seconds = m.at("solve_seconds").get<double>();
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: {}; delete it to solve the field again", json_path(dir), e.what()));
  }
  const std::string header = npy_header({f->ny, f->nx, kChannels});
  const auto want = header.size() + static_cast<uintmax_t>(f->nodes()) * kChannels * sizeof(double);
  std::ifstream in(npy_path(dir), std::ios::binary);
  std::string got(header.size(), '\0');
  if (!in.read(got.data(), static_cast<std::streamsize>(got.size())) || got != header ||
      fs::file_size(npy_path(dir)) != want)
    throw InputError(
        fmt::format("{}: not the ({}, {}, {}) float64 array field.json describes; delete both to "
                    "solve the field again",
                    npy_path(dir), f->ny, f->nx, kChannels));
  std::vector<double> v(static_cast<size_t>(f->nodes()) * kChannels);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  if (!in) throw InputError(fmt::format("{}: cannot read", npy_path(dir)));
  f->phi.resize(f->nodes());
  f->dir_x.resize(f->nodes());
  f->dir_y.resize(f->nodes());
  f->weight.resize(f->nodes());
  f->wall.resize(f->nodes());
  f->held.resize(f->nodes());
  for (int k = 0; k < f->nodes(); ++k) {
    const double* q = &v[static_cast<size_t>(k) * kChannels];
    f->phi[k] = q[0];
    f->dir_x[k] = q[1];
    f->dir_y[k] = q[2];
    f->weight[k] = q[3];
    f->wall[k] = q[4] != 0;
    f->held[k] = q[5] != 0;
  }
  return f;
}

void write_field(const std::string& dir, const Scenario& sc, const NavigationField& f) {
  ensure_directory(dir);
  std::vector<double> v(static_cast<size_t>(f.nodes()) * kChannels);
  for (int k = 0; k < f.nodes(); ++k) {
    double* q = &v[static_cast<size_t>(k) * kChannels];
    q[0] = f.phi[k];
    q[1] = f.dir_x[k];
    q[2] = f.dir_y[k];
    q[3] = f.weight[k];
    q[4] = f.wall[k];
    q[5] = f.held[k];
  }
  AtomicFile npy(npy_path(dir));
  npy.write(npy_header({f.ny, f.nx, kChannels}));
  npy.write(v.data(), v.size() * sizeof(double));
  npy.commit();
  json m = {{"scenario_hash", sc.hash},
            {"x0", f.x0},
            {"y0", f.y0},
            {"h", f.h},
            {"nx", f.nx},
            {"ny", f.ny},
            {"unknowns", f.unknowns},
            {"solve_seconds", f.solve_seconds}};
  write_file_atomic(json_path(dir), m.dump(2) + "\n");
}

std::shared_ptr<const NavigationField> obtain_field(const std::string& dir, const Scenario& sc, bool write) {
  if (sc.control.guidance.field != Guidance::harmonic || sc.obstacles.empty()) return nullptr;
  if (auto found = find_field(dir, sc)) return found;
  auto f = std::make_shared<const NavigationField>(solve_navigation_field(sc));
  if (write) write_field(dir, sc, *f);
  return f;
}

namespace {

// The field depends on the guidance's keys, the obstacles and the swarm, which contenders share.
bool same_guidance(const GuidanceDef& a, const GuidanceDef& b) {
  return a.field == b.field && a.walls == b.walls && a.spacing == b.spacing && a.inflation == b.inflation &&
         a.upstream == b.upstream && a.downstream == b.downstream && a.side == b.side &&
         a.stuck_angle == b.stuck_angle && a.blend == b.blend;
}

}  // namespace

std::vector<std::shared_ptr<const NavigationField>> contender_fields(const std::string& dir,
                                                                     const Scenario& sc,
                                                                     const std::vector<Contender>& contenders,
                                                                     bool write) {
  std::vector<std::shared_ptr<const NavigationField>> out(contenders.size());
  for (size_t i = 0; i < contenders.size(); ++i) {
    const Contender& c = contenders[i];
    for (size_t k = 0; k < i && !out[i]; ++k)
      if (out[k] && same_guidance(contenders[k].control.guidance, c.control.guidance)) out[i] = out[k];
    if (out[i]) continue;
    const std::string at = c.hash == sc.hash ? dir : (std::filesystem::path(dir) / c.name).string();
    if (write && at != dir) ensure_directory(at);
    out[i] = obtain_field(at, contender_scenario(sc, c), write);
  }
  return out;
}

}  // namespace polywall::store
