// `polywall diff`: compares two PNGs the way the golden tests do, for people and for CI.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli.h"
#include "app/commands.h"
#include "app/run_plan.h"
#include "render/image_diff.h"
#include "render/png.h"
#include "store/store.h"

namespace polywall::app {
namespace {

constexpr const char* kDiffHelp = R"(usage: polywall diff EXPECTED.png ACTUAL.png [OPTIONS]

Compares ACTUAL against EXPECTED. A pixel differs when any of its R, G, B, A channels moves by more
than the channel tolerance. Differing pixels that look like a shifted anti-aliased edge are set aside
(pixelmatch's detector: a pixel on a slope between a darker and a brighter neighbour, where one of them
lies in a flat region of both images). Images of different sizes always differ.

It prints the differing pixels (count and ratio), the anti-aliased pixels set aside, the largest
channel difference, the RMS error over all channels and the mean SSIM of the luma (8x8 windows).

options:
  --diff DIFF.png            also write a diff image: red where pixels differ, yellow where they were
                             set aside as anti-aliasing, over a faded grey copy of EXPECTED
  --channel-tolerance T      levels (0-255) a channel may move without its pixel differing (default 3)
  --max-differing-ratio R    fraction (0-1) of the pixels that may differ and still match (default 0)
  --json                     print the figures as one JSON object instead of text

exit codes: 0 the images match (same size, differing ratio <= R), 1 they differ,
            2 bad usage or a file that is missing, unreadable or not a whole PNG, or whose header
              claims a side over 16384 pixels or more pixels than fit in the memory available
)";

constexpr int kExitDiffer = 1;  // as diff(1) and cmp(1): the comparison worked, the inputs differ
constexpr double kDefaultMaxDifferingRatio = 0;

// The two inputs, the diff image and SSIM's buffers each hold about one image's RGBA bytes.
constexpr double kImagesInMemory = 4;

render::Image read_input(const std::string& path, const char* role) {
  try {
    const double budget = store::memory_budget_bytes() / kImagesInMemory;
    return render::read_png(
        path, static_cast<size_t>(std::min(budget, 4.0 * render::kMaxPngSide * render::kMaxPngSide)));
  } catch (const InputError& e) {
    // read_png names the path; say which of the two it was, since the exit code alone can't.
    throw InputError(fmt::format("{} image: {}", role, e.what()));
  }
}

std::string size_text(int w, int h) { return fmt::format("{}x{}", w, h); }

void print_json(const render::ImageDiffResult& r, const std::string& expected, const std::string& actual,
                const std::string& diff_path, int tolerance, double max_ratio, bool pass) {
  nlohmann::ordered_json j;
  j["expected"] = expected;
  j["actual"] = actual;
  j["match"] = pass;
  j["size_mismatch"] = r.size_mismatch;
  j["expected_size"] = {r.expected_width, r.expected_height};
  j["actual_size"] = {r.actual_width, r.actual_height};
  j["channel_tolerance"] = tolerance;
  j["max_differing_ratio"] = max_ratio;
  j["pixels"] = r.total_pixels;
  j["differing_pixels"] = r.differing_pixels;
  j["differing_ratio"] = r.differing_ratio;
  j["antialiased_pixels"] = r.antialiased_pixels;
  j["max_channel_delta"] = r.max_channel_delta;
  j["rms_error"] = r.rms_error;
  j["ssim"] = r.ssim;
  j["diff"] = diff_path.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(diff_path);
  fmt::print("{}\n", j.dump(2));
}

void print_text(const render::ImageDiffResult& r, const std::string& expected, const std::string& actual,
                const std::string& diff_path, int tolerance, double max_ratio, bool pass) {
  fmt::print("{} vs {}: {}\n", expected, actual, pass ? "match" : "DIFFER");
  if (r.size_mismatch)
    fmt::print("  size               {} expected, {} actual (a size mismatch always differs)\n",
               size_text(r.expected_width, r.expected_height), size_text(r.actual_width, r.actual_height));
  else
    fmt::print("  size               {}\n", size_text(r.expected_width, r.expected_height));
  fmt::print("  differing pixels   {} of {} ({:.4f}%; allowed {:.4f}%) at channel tolerance {}\n",
             r.differing_pixels, r.total_pixels, 100 * r.differing_ratio, 100 * max_ratio, tolerance);
  fmt::print("  anti-aliased       {} pixels set aside\n", r.antialiased_pixels);
  fmt::print("  max channel delta  {}\n", r.max_channel_delta);
  fmt::print("  RMS error          {:.3f} levels\n", r.rms_error);
  fmt::print("  SSIM               {:.5f}\n", r.ssim);
  if (!diff_path.empty()) fmt::print("  diff image         {}\n", diff_path);
}

}  // namespace

int diff_command(int argc, char** argv) {
  const auto parsed =
      cli::Args::parse(argc, argv, {"diff", "channel-tolerance", "max-differing-ratio"}, {"json"}, kDiffHelp);
  if (!parsed) return kExitOk;
  const cli::Args& args = *parsed;
  if (args.positionals().size() != 2)
    throw InputError(
        fmt::format("expected EXPECTED.png ACTUAL.png, got {} file argument(s); see polywall diff --help",
                    args.positionals().size()));
  const std::string& expected_path = args.positionals()[0];
  const std::string& actual_path = args.positionals()[1];
  render::ImageDiffOptions options;
  options.channel_tolerance =
      static_cast<int>(args.integer("channel-tolerance", 0, 255).value_or(options.channel_tolerance));
  const double max_ratio = args.number("max-differing-ratio", 0, 1).value_or(kDefaultMaxDifferingRatio);
  const std::string diff_path = args.value_or("diff", "");
  options.want_diff_image = !diff_path.empty();
  // A slip of the arguments must not overwrite the golden it was comparing against.
  for (const std::string* input : {&expected_path, &actual_path}) {
    std::error_code ec;
    if (!diff_path.empty() && (diff_path == *input || std::filesystem::equivalent(diff_path, *input, ec)))
      throw InputError(fmt::format("--diff {} would overwrite an input image", diff_path));
  }

  const render::Image expected = read_input(expected_path, "expected");
  const render::Image actual = read_input(actual_path, "actual");
  const render::ImageDiffResult result = render::compare_images(expected, actual, options);
  if (!diff_path.empty()) render::write_png(diff_path, result.diff_image);  // atomic, via store/output_file.h

  const bool pass = render::diff_passes(result, max_ratio);
  if (args.flag("json"))
    print_json(result, expected_path, actual_path, diff_path, options.channel_tolerance, max_ratio, pass);
  else
    print_text(result, expected_path, actual_path, diff_path, options.channel_tolerance, max_ratio, pass);
  return pass ? kExitOk : kExitDiffer;
}

}  // namespace polywall::app
