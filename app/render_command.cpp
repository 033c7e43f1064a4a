// `polywall render`: snapshots, trajectory overlays, frame sequences and video of a scenario.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>

#include "app/cli.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_plan.h"
#include "render/render.h"
#include "render/video.h"
#include "sim/run.h"
#include "store/field_file.h"
#include "store/output_file.h"
#include "store/output_folder.h"
#include "store/output_path.h"
#include "store/store.h"

namespace polywall::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kHelp = R"(usage: polywall render SCENARIO [options]

Draws the scenario's swarm off-screen (OpenGL 3.3 core, no display needed). Every PNG gets a sidecar
JSON of the same name (.json) with the world-to-pixel transform, the step, the method and the scenario.
Trajectories come from DIR/<method>/trajectory.npy when `polywall run` left them there for this same
scenario (same hash); otherwise the scenario is simulated first.

outputs (any combination; with none of them, --snapshots --trajectories):
  --snapshots        DIR/<method>/snapshot-<step>.png for each of the scenario's "snapshots" steps, and
                     DIR/<method>/snapshots.png with all of them stacked (the Fig. 6 layout)
  --trajectories     DIR/<method>/trajectories.png: every robot's path thin, tracked robots' paths thick
                     and coloured, obstacles on top (upper Figs. 7, 9, 10)
  --frames           DIR/<method>/frames/frame-<step>.png every N steps (--every)
  --video FILE.mp4   the same frames as an H.264 (yuv420p) MP4 through ffmpeg, which must be on PATH;
                     with both methods, needs --side-by-side

options:
  --method M         potential, polygon_wall, orca or both (default both: every method the scenario
                     defines); with `contenders`, those that run M
  --contenders A,B   draw only these contenders, in this order (default: all); folders are named after
                     them (DIR/<contender>/, the method's name without `contenders`)
  --out DIR          output folder (default out/<scenario name>)
  --every N          steps between frames of --frames and --video (default 10)
  --fps F            frames per second of --video (default 30)
  --side-by-side     --frames and --video show both methods in one labelled frame; frames then go to
                     DIR/side_by_side/frames/
  --size WxH         image size in pixels (default 1280x720); --video rounds it down to even numbers
  --gl B             osmesa (default) or egl (EGL surfaceless, OSMesa's successor in Mesa >= 25.1)
  --colour C         plain (default), pressure or safety: snapshots, frames and video colour each robot
                     by its MPS pressure P_i, or by the safety filter's correction |u_i - u_nom_i| of
                     the step from that frame (viridis, one scale for the whole run, with a colour bar).
                     pressure needs a scenario with control.collision {"law": "mps"}, safety one with
                     control.safety {"filter": "barrier"}; the files get "-pressure" or "-safety" in
                     their names: snapshot-<step>-safety.png, snapshots-safety.png, frames-safety/
  --field            draws the navigation field under the swarm (snapshots, trajectories, frames, video): an
                     arrow grid of the goal term's direction, blue where it bends, grey where it is the
                     paper's +x, and a light tint where the straight pull is held. Needs a scenario with
                     control.guidance {"field": "harmonic"}; the field is the one stored in DIR for this
                     scenario (field.npy), else solved; the files get "-field" in their names
  --quiet            no progress bar and no summary (the bar is shown only on a terminal anyway)
  --help             this text

The view fits the swarm's whole path and the obstacles, unless the scenario sets "view".

exit codes: 0 ok, 1 runtime failure (renderer, ffmpeg, disk), 2 bad input or usage
)";

struct Plan {
  Scenario scenario;
  std::vector<Contender> contenders;
  std::string dir;
  bool snapshots = false, trajectories = false, frames = false, side_by_side = false, quiet = false;
  std::optional<std::string> video;
  int every = 10, fps = 30, width = 1280, height = 720;
  render::Backend backend = render::kDefaultBackend;
  render::RobotColour colour = render::RobotColour::plain;  // --colour
  bool field = false;                                       // --field
};

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 8192 || h > 8192)
    throw InputError(fmt::format("--size {}: expected WxH with 16 <= W, H <= 8192, like 1280x720", s));
  return {w, h};
}

Plan make_plan(const cli::Args& args) {
  if (args.positionals().size() != 1) throw InputError("expected one SCENARIO file (see --help)");
  Plan p;
  p.snapshots = args.flag("snapshots");
  p.trajectories = args.flag("trajectories");
  p.frames = args.flag("frames");
  p.side_by_side = args.flag("side-by-side");
  p.quiet = args.flag("quiet");
  p.field = args.flag("field");
  p.video = args.value("video");
  const bool moving = p.frames || p.video;
  if (args.value("every") && !moving) throw InputError("--every applies to --frames and --video; add one");
  if (args.value("fps") && !p.video) throw InputError("--fps applies to --video; add it");
  if (p.side_by_side && !moving) throw InputError("--side-by-side applies to --frames and --video; add one");
  p.every = static_cast<int>(args.integer("every", 1, 1'000'000'000).value_or(10));
  p.fps = static_cast<int>(args.integer("fps", 1, 240).value_or(30));
  std::tie(p.width, p.height) = parse_size(args.value_or("size", "1280x720"));
  std::string gl = args.value_or("gl", render::backend_name(render::kDefaultBackend));
  auto backend = render::parse_backend(gl);
  if (!backend) throw InputError(fmt::format("--gl {}: expected osmesa or egl", gl));
  p.backend = *backend;
  if (p.video) {
    // Before any simulation: a missing encoder must not cost the user a run.
    if (render::find_program("ffmpeg").empty())
      throw InputError("--video needs the ffmpeg program on PATH (Debian: apt-get install ffmpeg)");
    if (fs::path(*p.video).extension() != ".mp4")
      throw InputError(fmt::format("--video {}: the file name must end in .mp4", *p.video));
    p.width -= p.width % 2;  // yuv420p halves chroma: both sides must be even
    p.height -= p.height % 2;
  }
  if (!p.snapshots && !p.trajectories && !moving) p.snapshots = p.trajectories = true;

  const std::string colour = args.value_or("colour", "plain");
  if (colour != "plain" && colour != "pressure" && colour != "safety")
    throw InputError(fmt::format("--colour {}: expected plain, pressure or safety", colour));
  p.colour = colour == "pressure" ? render::RobotColour::pressure
             : colour == "safety" ? render::RobotColour::safety
                                  : render::RobotColour::plain;
  if (p.colour != render::RobotColour::plain && !p.snapshots && !moving)
    throw InputError(fmt::format("--colour {} colours --snapshots, --frames and --video; add one", colour));

  p.scenario = load_scenario(args.positionals()[0]);
  if (p.colour == render::RobotColour::pressure && p.scenario.control.collision.law != CollisionLaw::mps)
    throw InputError(
        fmt::format("--colour pressure: {} uses the Gaussian repulsion, which has no pressure; "
                    "set control.collision to {{\"law\": \"mps\"}}",
                    p.scenario.source));
  if (p.colour == render::RobotColour::safety && p.scenario.control.safety.filter == SafetyFilter::none)
    throw InputError(
        fmt::format("--colour safety: {} runs without the safety filter, which corrects nothing; "
                    "set control.safety to {{\"filter\": \"barrier\"}}",
                    p.scenario.source));
  if (p.field && (p.scenario.control.guidance.field != Guidance::harmonic || p.scenario.obstacles.empty()))
    throw InputError(
        fmt::format("--field: {} has no navigation field; set control.guidance to "
                    "{{\"field\": \"harmonic\"}} (and give it obstacles)",
                    p.scenario.source));
  p.contenders =
      select_contenders(p.scenario, args.value_or("method", "both"), args.value_or("contenders", ""));
  if (p.side_by_side && p.contenders.size() < 2)
    throw InputError("--side-by-side needs both methods (--method both, and a scenario defining both)");
  if (p.video && p.contenders.size() > 1 && !p.side_by_side)
    throw InputError("--video makes one film: add --side-by-side, or choose one --method");
  if (args.flag("snapshots") && p.scenario.snapshots.empty())
    throw InputError(fmt::format("--snapshots: {} lists no \"snapshots\" steps", p.scenario.source));
  p.dir = args.value_or("out", path_inside("out", p.scenario.name));
  return p;
}

// Every step some output draws, ascending.
std::vector<int> needed_steps(const Plan& p) {
  std::vector<int> steps;
  if (p.snapshots) steps = p.scenario.snapshots;
  if (p.frames || p.video)
    for (int s = 0; s <= p.scenario.steps; s += p.every) steps.push_back(s);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

// Runs left by `polywall run` when they hold every step drawn, else a fresh simulation of the methods
// missing.
std::vector<RunResult> obtain_runs(const Plan& p, const std::vector<int>& steps,
                                   std::shared_ptr<const NavigationField> field) {
  // Keep only what is drawn: the gcd of the steps wanted, or every step for the paths.
  const int save_every = store::save_every_for(steps, p.trajectories ? 1 : 0);
  Progress progress(fmt::format("simulate {}", p.scenario.name), !p.quiet && Progress::stderr_is_terminal());
  // The field given is the scenario's own: only a contender running the scenario's control steers by it.
  const auto options_for = [&](const Contender& c) {
    RunOptions o;
    o.progress = [&progress, name = c.name](Method, int done, int total) {
      progress.update(name, done, total);
    };
    if (c.hash == p.scenario.hash) o.field = field;
    return o;
  };
  store::ObtainedRuns got =
      store::reuse_or_simulate(p.dir, p.scenario, p.contenders, save_every, options_for, 0);
  progress.finish();
  if (got.reused.size() == p.contenders.size() && !p.quiet)
    fmt::print("using the trajectories in {}\n", p.dir);
  return std::move(got.runs);
}

std::string frame_name(int step) { return fmt::format("frame-{:06d}.png", step); }

// What every output kind draws from: the plan, the loaded runs, their shared camera (the scene) and one
// renderer; `written` counts the images for the summary.
struct Drawing {
  const Plan& p;
  const std::vector<RunResult>& runs;
  const render::Scene& scene;
  render::Renderer& renderer;
  std::string
      tag;  // "-pressure" or "-safety" in the names of images coloured by value, "-field" with the field
  int written = 0;

  void write(const std::string& path, const render::Frame& frame, int level = render::kPngSmall) {
    render::write_frame(path, frame, level);
    ++written;
  }
};

// DIR/<method>/snapshot-<step>.png for each of the scenario's snapshot steps, and the stacked strip.
void write_snapshots(Drawing& d, size_t k, const std::string& sub) {
  for (int s : d.p.scenario.snapshots)
    d.write(fmt::format("{}/snapshot-{}{}.png", sub, s, d.tag), d.renderer.snapshot(d.scene, k, s));
  d.write(sub + "/snapshots" + d.tag + ".png", d.renderer.strip(d.scene, k, d.p.scenario.snapshots));
}

// DIR/<method>/trajectories.png: the overlay of every path.
void write_trajectories(Drawing& d, size_t k, const std::string& sub) {
  d.write(sub + "/trajectories" + (d.p.field ? "-field" : "") + ".png", d.renderer.trajectories(d.scene, k));
}

// Every --every-th step, the frames' and the film's.
std::vector<int> frame_steps(const Plan& p) {
  std::vector<int> steps;
  for (int s = 0; s <= p.scenario.steps; s += p.every) steps.push_back(s);
  return steps;
}

// One panel's moving picture: run k's frames (or both methods' side by side), written as PNGs under
// `folder` when --frames asks and encoded into --video when it is given.
void write_moving(Drawing& d, size_t k, Progress& progress, long long& done, long long total) {
  const Plan& p = d.p;
  const std::vector<int> steps = frame_steps(p);
  const std::string folder =
      (fs::path(p.dir) / (p.side_by_side ? "side_by_side" : d.runs[k].contender) / ("frames" + d.tag))
          .string();
  if (p.frames) ensure_directory(folder);
  auto draw = [&](int s) {
    return p.side_by_side ? d.renderer.side_by_side(d.scene, s) : d.renderer.snapshot(d.scene, k, s);
  };
  auto keep = [&](const render::Frame& f, int s) {
    if (p.frames) d.write(folder + "/" + frame_name(s), f, render::kPngFast);
    progress.update("frames", ++done, total);
  };
  if (p.video) {
    render::write_video({*p.video, p.width, p.height, steps, p.every, render::VideoOptions{.fps = p.fps}},
                        draw, keep);
    store::note_output(*p.video);
  } else {
    for (int s : steps) keep(draw(s), s);
  }
}

// --frames and --video: one film, and frame folders per method or one for side-by-side frames.
void write_frames_and_video(Drawing& d) {
  const Plan& p = d.p;
  std::vector<size_t> panels =
      p.side_by_side || p.video ? std::vector<size_t>{0} : std::vector<size_t>(d.runs.size());
  std::iota(panels.begin(), panels.end(), 0);
  Progress progress(fmt::format("render {}", p.scenario.name), !p.quiet && Progress::stderr_is_terminal());
  const long long total = static_cast<long long>(frame_steps(p).size() * panels.size());
  long long done = 0;
  for (size_t k : panels) write_moving(d, k, progress, done, total);
  progress.finish();
}

void print_summary(const Plan& p, int written) {
  std::vector<std::string> what;
  if (written > 0) what.push_back(fmt::format("{} images under {}", written, p.dir));
  if (p.video) what.push_back(*p.video);
  fmt::print("{}: wrote {} ({}x{}, {})\n", p.scenario.name, fmt::join(what, " and "), p.width, p.height,
             render::backend_name(p.backend));
}

}  // namespace

int render_command(int argc, char** argv) {
  const auto args = cli::Args::parse(
      argc, argv, {"method", "contenders", "out", "every", "video", "fps", "size", "gl", "colour"},
      {"snapshots", "trajectories", "frames", "side-by-side", "quiet", "field"}, kHelp);
  if (!args) return kExitOk;
  const Plan p = make_plan(*args);
  // Render reads the runs it finds and adds figures: a failure leaves their status as it was.
  store::claim_output_folder(p.dir, store::Sharing::exclusive, store::RunFiles::untouched);
  store::note_scenario(p.scenario);
  if (p.video && fs::path(*p.video).has_parent_path())
    ensure_directory(fs::path(*p.video).parent_path().string());
  // With --field, the field once, for the drawing and the runs if they must be simulated: stored in DIR,
  // else solved and kept there. Without, a run to simulate solves its own (store::reuse_or_simulate).
  const std::shared_ptr<const NavigationField> field =
      p.field ? store::obtain_field(p.dir, p.scenario, true) : nullptr;
  const std::vector<RunResult> runs = obtain_runs(p, needed_steps(p), field);
  std::vector<const RunResult*> run_ptrs;
  for (const auto& r : runs) run_ptrs.push_back(&r);
  render::Scene scene = render::make_scene(p.scenario, run_ptrs);
  if (p.colour == render::RobotColour::pressure) render::colour_by_pressure(scene);
  if (p.colour == render::RobotColour::safety) render::colour_by_correction(scene);
  if (p.field) scene.field = field.get();
  render::Renderer renderer(p.backend, p.width, p.height);

  const char* tag = p.colour == render::RobotColour::pressure ? "-pressure"
                    : p.colour == render::RobotColour::safety ? "-safety"
                                                              : "";
  Drawing d{p, runs, scene, renderer, std::string(tag) + (p.field ? "-field" : "")};
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string sub = (fs::path(p.dir) / runs[k].contender).string();
    ensure_directory(sub);
    // The scenario's snapshots are empty only by default, never when --snapshots asks for them.
    if (p.snapshots && !p.scenario.snapshots.empty()) write_snapshots(d, k, sub);
    if (p.trajectories) write_trajectories(d, k, sub);
  }
  if (p.frames || p.video) write_frames_and_video(d);
  if (!p.quiet) print_summary(p, d.written);
  return kExitOk;
}

}  // namespace polywall::app
