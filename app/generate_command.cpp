// `polywall generate field`: a scenario file with random obstacles ahead of a base scenario's swarm.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/commands.h"
#include "scenario/error.h"
#include "scenario/field_generator.h"
#include "scenario/scenario.h"
#include "scenario/scenario_json.h"
#include "store/output_file.h"

namespace polywall::app {

namespace {

constexpr const char* kHelp = R"(usage: polywall generate field --seed S --count K [OPTIONS]

Writes a valid scenario file with K random obstacles in a band ahead of the swarm. The same arguments
always give the same bytes, on any machine. The file's description records the command line.

Each obstacle is a convex polygon of 3 to 8 vertices, a concave star of 6 or 8 vertices, or a circle,
with a size (the radius of the circle about its centre that holds it) drawn from the size range. No two
obstacles come closer than the gap. The band starts 10 d* ahead of the swarm's front, runs --length
along x, and spans the swarm's y extent plus 5 d* on each side.

  --seed S             random seed, 0 .. 2^63-1 (required)
  --count K            number of obstacles, 1 .. 1000 (required)
  --base FILE          take the swarm, gains, methods, steps, tracked robots and snapshots from FILE
                       (its obstacles and view are dropped); default: the paper's swarm and gains,
                       3000 steps
  --gap G              least distance between two obstacles' boundaries (default 2 d*)
  --size-range A B     obstacle sizes, 0 < A <= B (default 1 4)
  --length L           the band's length along x (default 40)
  --out FILE           write here (default: stdout)
)";

// "--size-range A B" takes two values; the shared parser takes one, so the pair is joined first.
std::vector<std::string> join_size_range(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--size-range") {
      if (i + 2 >= argc) throw InputError("option --size-range needs two values, A B");
      a += fmt::format("={} {}", argv[i + 1], argv[i + 2]);
      i += 2;
    }
    out.push_back(a);
  }
  return out;
}

std::pair<double, double> size_range(const std::string& v) {
  double lo = 0, hi = 0;
  char tail = 0;
  if (std::sscanf(v.c_str(), "%lf %lf %c", &lo, &hi, &tail) != 2 || !std::isfinite(lo) || !std::isfinite(hi))
    throw InputError(fmt::format("--size-range: expected two numbers A B, got \"{}\"", v));
  if (!(lo > 0 && lo <= hi))
    throw InputError(fmt::format("--size-range: expected 0 < A <= B, got {} {}", lo, hi));
  return {lo, hi};
}

// The base: a file's swarm and methods, or the paper's (the structs' defaults are Tables 1 and 2).
Scenario base_scenario(const std::optional<std::string>& file) {
  if (file) return load_scenario(*file);
  Scenario sc;
  sc.potential = PotentialDef{};
  sc.polygon_wall = PolygonWallDef{};
  sc.snapshots = {0, 600, 1200, 1800, 2400, 3000};
  return sc;
}

nlohmann::ordered_json shape_json(const FieldShape& s, size_t k) {
  nlohmann::ordered_json j;
  j["name"] = fmt::format("field-{}", k);
  if (s.type == ObstacleType::circle) {
    j["type"] = "circle";
    j["center"] = {s.center.x(), s.center.y()};
    j["radius"] = s.radius;
    return j;
  }
  j["type"] = "polygon";
  j["vertices"] = nlohmann::ordered_json::array();
  for (const auto& v : s.vertices) j["vertices"].push_back({v.x(), v.y()});
  return j;
}

// The arguments that made the file, without --out: the output's place does not change its bytes.
std::string command_line(const std::vector<std::string>& args) {
  std::string out = "polywall generate";
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      ++i;
      continue;
    }
    if (args[i].rfind("--out=", 0) == 0) continue;
    std::string a = args[i];
    if (auto eq = a.find("--size-range="); eq == 0) a = "--size-range " + a.substr(13);
    out += " " + a;
  }
  return out;
}

}  // namespace

int generate_command(int argc, char** argv) {
  const std::vector<std::string> joined = join_size_range(argc, argv);
  std::vector<char*> ptrs;
  for (const auto& s : joined) ptrs.push_back(const_cast<char*>(s.c_str()));
  const auto parsed =
      cli::Args::parse(static_cast<int>(ptrs.size()), ptrs.data(),
                       {"seed", "count", "base", "gap", "size-range", "length", "out"}, {}, kHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals() != std::vector<std::string>{"field"})
    throw InputError("expected the kind of scenario to generate: `polywall generate field ...` (see --help)");
  if (!args.value("seed") || !args.value("count"))
    throw InputError("--seed and --count are required (see --help)");

  const Scenario base = base_scenario(args.value("base"));
  FieldSpec spec;
  spec.seed = static_cast<std::uint64_t>(*args.integer("seed", 0, std::numeric_limits<long long>::max()));
  spec.count = static_cast<int>(*args.integer("count", 1, 1000));
  spec.gap = args.number("gap", 0, 1e9).value_or(2 * base.swarm.spacing);
  if (auto r = args.value("size-range")) std::tie(spec.size_lo, spec.size_hi) = size_range(*r);
  const Band tall = field_band(base.swarm, spec);
  spec.length = args.number("length", 0, 1e9).value_or(40.0);
  if (!(spec.length >= 2 * spec.size_hi) || tall.y1 - tall.y0 < 2 * spec.size_hi)
    throw InputError(
        fmt::format("the band ({:g} x {:g}) is too small for obstacles of size {:g}; lengthen it "
                    "with --length or lower --size-range",
                    spec.length, tall.y1 - tall.y0, spec.size_hi));

  const FieldResult field = generate_field(base.swarm, spec);
  if (!field.error.empty()) throw InputError(field.error);

  nlohmann::ordered_json j = scenario_to_json(base);
  j["name"] = fmt::format("field-{}", spec.seed);
  j["description"] = fmt::format("{} random obstacles, made by: {}", spec.count, command_line(joined));
  j["obstacles"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < field.shapes.size(); ++k) j["obstacles"].push_back(shape_json(field.shapes[k], k));
  j.erase("view");  // the base's view framed other obstacles
  // Through the parser: the file is validated, and its centres and sizes are the parser's defaults.
  const std::string text = pretty_json(scenario_to_json(parse_scenario(j.dump(), "the generated scenario")));
  if (auto out = args.value("out"))
    write_file_atomic(*out, text);
  else
    fmt::print("{}", text);
  return kExitOk;
}

}  // namespace polywall::app
