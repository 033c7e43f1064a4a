// `polywall render`: snapshots, trajectory overlays, frame sequences and video of a scenario.
#include <filesystem>
#include <numeric>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/commands.h"
#include "app/output_folder.h"
#include "app/progress.h"
#include "app/run_files.h"
#include "app/run_plan.h"
#include "render/output_file.h"
#include "render/render.h"
#include "render/video.h"
#include "sim/run.h"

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
  --method M         potential, polygon_wall or both (default both: every method the scenario defines)
  --out DIR          output folder (default out/<scenario name>)
  --every N          steps between frames of --frames and --video (default 10)
  --fps F            frames per second of --video (default 30)
  --side-by-side     --frames and --video show both methods in one labelled frame; frames then go to
                     DIR/side-by-side/frames/
  --size WxH         image size in pixels (default 1280x720); --video rounds it down to even numbers
  --gl B             osmesa (default) or egl (EGL surfaceless, OSMesa's successor in Mesa >= 25.1)
  --quiet            no progress bar and no summary (the bar is shown only on a terminal anyway)
  --help             this text

The view fits the swarm's whole path and the obstacles, unless the scenario sets "view".

exit codes: 0 ok, 1 runtime failure (renderer, ffmpeg, disk), 2 bad input or usage
)";

struct Plan {
  Scenario scenario;
  std::vector<Method> methods;
  std::string dir;
  bool snapshots = false, trajectories = false, frames = false, side_by_side = false, quiet = false;
  std::optional<std::string> video;
  int every = 10, fps = 30, width = 1280, height = 720;
  render::Backend backend = render::kDefaultBackend;
};

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
      w > 8192 || h > 8192)
    throw cli::InputError(fmt::format("--size {}: expected WxH with 16 <= W, H <= 8192, like 1280x720", s));
  return {w, h};
}

Plan make_plan(int argc, char** argv) {
  cli::Args args(argc, argv, {"method", "out", "every", "video", "fps", "size", "gl"},
                 {"snapshots", "trajectories", "frames", "side-by-side", "quiet", "help"});
  if (args.positionals().size() != 1) throw cli::InputError("expected one SCENARIO file (see --help)");
  Plan p;
  p.snapshots = args.flag("snapshots");
  p.trajectories = args.flag("trajectories");
  p.frames = args.flag("frames");
  p.side_by_side = args.flag("side-by-side");
  p.quiet = args.flag("quiet");
  p.video = args.value("video");
  const bool moving = p.frames || p.video;
  if (args.value("every") && !moving) throw cli::InputError("--every applies to --frames and --video; add one");
  if (args.value("fps") && !p.video) throw cli::InputError("--fps applies to --video; add it");
  if (p.side_by_side && !moving) throw cli::InputError("--side-by-side applies to --frames and --video; add one");
  p.every = static_cast<int>(args.integer("every", 1, 1'000'000'000).value_or(10));
  p.fps = static_cast<int>(args.integer("fps", 1, 240).value_or(30));
  std::tie(p.width, p.height) = parse_size(args.value_or("size", "1280x720"));
  std::string gl = args.value_or("gl", render::backend_name(render::kDefaultBackend));
  auto backend = render::parse_backend(gl);
  if (!backend) throw cli::InputError(fmt::format("--gl {}: expected osmesa or egl", gl));
  p.backend = *backend;
  if (p.video) {
    // Before any simulation: a missing encoder must not cost the user a run.
    if (render::find_program("ffmpeg").empty())
      throw cli::InputError("--video needs the ffmpeg program on PATH (Debian: apt-get install ffmpeg)");
    if (fs::path(*p.video).extension() != ".mp4")
      throw cli::InputError(fmt::format("--video {}: the file name must end in .mp4", *p.video));
    p.width -= p.width % 2;  // yuv420p halves chroma: both sides must be even
    p.height -= p.height % 2;
  }
  if (!p.snapshots && !p.trajectories && !moving) p.snapshots = p.trajectories = true;

  p.scenario = load_scenario(args.positionals()[0]);
  p.methods = select_methods(p.scenario, args.value_or("method", "both"));
  if (p.side_by_side && p.methods.size() < 2)
    throw cli::InputError("--side-by-side needs both methods (--method both, and a scenario defining both)");
  if (p.video && p.methods.size() > 1 && !p.side_by_side)
    throw cli::InputError("--video makes one film: add --side-by-side, or choose one --method");
  if (args.flag("snapshots") && p.scenario.snapshots.empty())
    throw cli::InputError(fmt::format("--snapshots: {} lists no \"snapshots\" steps", p.scenario.source));
  p.dir = args.value_or("out", (fs::path("out") / p.scenario.name).string());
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

bool usable(const RunResult& run, const Plan& p, const std::vector<int>& steps) {
  if (run.steps != p.scenario.steps) return false;
  if (p.trajectories && run.save_every != 1) return false;  // paths want every step
  for (int s : steps)
    if (s % run.save_every) return false;
  return true;
}

// Runs left by `polywall run` when they fit, else a fresh simulation of the methods missing.
std::vector<RunResult> obtain_runs(const Plan& p, const std::vector<int>& steps) {
  std::vector<std::optional<RunResult>> found;
  std::vector<Method> missing;
  for (Method m : p.methods) {
    auto run = load_run_trajectory(p.dir, p.scenario, m);
    if (run && !usable(*run, p, steps)) run.reset();
    if (!run) missing.push_back(m);
    found.push_back(std::move(run));
  }
  if (!missing.empty()) {
    RunOptions opt;
    // Keep only what is drawn: the gcd of the steps wanted, or every step for the paths.
    int g = 0;
    for (int s : steps) g = std::gcd(g, s);
    opt.save_every = p.trajectories || g == 0 ? 1 : g;
    check_resources(p.scenario, p.scenario.steps, opt.save_every, missing.size(), "");
    Progress progress(fmt::format("simulate {}", p.scenario.name), !p.quiet && Progress::stderr_is_terminal());
    opt.progress = [&](Method m, int done, int total) { progress.update(method_name(m), done, total); };
    std::vector<RunResult> fresh = simulate_methods(p.scenario, missing, opt);
    progress.finish();
    size_t k = 0;
    for (auto& f : found)
      if (!f) f = std::move(fresh[k++]);
  } else if (!p.quiet) {
    fmt::print("using the trajectories in {}\n", p.dir);
  }
  std::vector<RunResult> runs;
  for (auto& f : found) runs.push_back(std::move(*f));
  return runs;
}

std::string frame_name(int step) { return fmt::format("frame-{:06d}.png", step); }

}  // namespace

int render_command(int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") return fmt::print("{}", kHelp), cli::kExitOk;
  const Plan p = make_plan(argc, argv);
  claim_output_folder(p.dir);
  note_scenario(p.scenario);
  if (p.video && fs::path(*p.video).has_parent_path()) ensure_directory(fs::path(*p.video).parent_path().string());
  const std::vector<int> steps = needed_steps(p);
  const std::vector<RunResult> runs = obtain_runs(p, steps);
  std::vector<const RunResult*> run_ptrs;
  for (const auto& r : runs) run_ptrs.push_back(&r);
  const render::Scene scene = render::make_scene(p.scenario, run_ptrs);
  render::Renderer renderer(p.backend, p.width, p.height);

  int written = 0;
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string sub = (fs::path(p.dir) / method_name(runs[k].method)).string();
    ensure_directory(sub);
    if (p.snapshots && !p.scenario.snapshots.empty()) {  // empty only by default, never when asked for
      for (int s : p.scenario.snapshots) {
        render::write_frame(fmt::format("{}/snapshot-{}.png", sub, s), renderer.snapshot(scene, k, s));
        ++written;
      }
      render::write_frame(sub + "/snapshots.png", renderer.strip(scene, k, p.scenario.snapshots));
      ++written;
    }
    if (p.trajectories) {
      render::write_frame(sub + "/trajectories.png", renderer.trajectories(scene, k));
      ++written;
    }
  }

  if (p.frames || p.video) {
    std::vector<int> frame_steps;
    for (int s = 0; s <= p.scenario.steps; s += p.every) frame_steps.push_back(s);
    // One film; frame folders per method, or one for side-by-side frames.
    std::vector<size_t> panels = p.side_by_side ? std::vector<size_t>{0} : std::vector<size_t>(runs.size());
    std::iota(panels.begin(), panels.end(), 0);
    std::unique_ptr<render::VideoEncoder> video;
    if (p.video) video = std::make_unique<render::VideoEncoder>(*p.video, p.width, p.height, render::VideoOptions{.fps = p.fps});
    Progress progress(fmt::format("render {}", p.scenario.name), !p.quiet && Progress::stderr_is_terminal());
    long long total = static_cast<long long>(frame_steps.size() * panels.size()), done = 0;
    nlohmann::json first_sidecar;
    for (size_t k : panels) {
      const std::string folder =
          (fs::path(p.dir) / (p.side_by_side ? "side-by-side" : method_name(runs[k].method)) / "frames").string();
      if (p.frames) ensure_directory(folder);
      for (int s : frame_steps) {
        render::Frame f = p.side_by_side ? renderer.side_by_side(scene, s) : renderer.snapshot(scene, k, s);
        if (first_sidecar.is_null()) first_sidecar = nlohmann::json::parse(render::sidecar_json(f));
        if (p.frames) {
          render::write_frame(folder + "/" + frame_name(s), f, render::kPngFast);
          ++written;
        }
        if (video) video->add(std::move(f.image));
        progress.update("frames", ++done, total);
      }
    }
    if (video) {
      video->finish();
      note_output(*p.video);
      // The video's sidecar: the transform is the same in every frame.
      first_sidecar["kind"] = "video";
      first_sidecar["fps"] = p.fps;
      first_sidecar["frames"] = video->frames();
      first_sidecar["every"] = p.every;
      first_sidecar.erase("step");
      for (auto& panel : first_sidecar["panels"]) panel.erase("step");
      write_file_atomic(fs::path(*p.video).replace_extension(".json").string(), first_sidecar.dump(2) + "\n");
    }
    progress.finish();
  }
  if (!p.quiet) {
    std::vector<std::string> what;
    if (written > 0) what.push_back(fmt::format("{} images under {}", written, p.dir));
    if (p.video) what.push_back(*p.video);
    fmt::print("{}: wrote {} ({}x{}, {})\n", p.scenario.name, fmt::join(what, " and "), p.width, p.height,
               render::backend_name(p.backend));
  }
  return cli::kExitOk;
}

}  // namespace polywall::app
