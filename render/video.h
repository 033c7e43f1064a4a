// H.264 video through the ffmpeg command-line tool: raw yuv420p frames (converted from RGBA here) in on
// a pipe, an MP4 out (plays in browsers; +faststart puts the index first so it streams).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/render.h"

namespace polywall::render {

// The full path of `program` found on PATH, or "" when it is not there.
std::string find_program(const std::string& program);

struct VideoOptions {
  int fps = 30;
  std::string preset = "veryfast";  // x264 speed/size trade-off; "veryfast" keeps encode near render speed
  int crf = 20;                     // x264 quality: lower is better and bigger
};

class VideoEncoder {
 public:
  // Starts ffmpeg writing `path`. width and height must be even (yuv420p halves chroma). The file appears
  // at `path` only once finish() succeeds. Throws RenderError (no ffmpeg, cannot start it).
  VideoEncoder(const std::string& path, int width, int height, const VideoOptions& options = {});
  // Without finish(): stops ffmpeg and leaves no file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Converts the frame to YUV 4:2:0 and hands it to the writer thread; returns at once unless the frame
  // before is still waiting for ffmpeg, so rendering the next frame overlaps encoding this one. Throws
  // RenderError with the tail of ffmpeg's stderr when ffmpeg has failed.
  void add(const Image& frame);
  // Waits for ffmpeg and publishes the file. Throws RenderError with the tail of ffmpeg's stderr.
  void finish();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One film of drawn frames, for write_video.
struct VideoSpec {
  std::string path;  // FILE.mp4; its sidecar is FILE.json
  int width = 0;     // even (yuv420p halves chroma), as the frames drawn
  int height = 0;
  std::vector<int> steps;  // the step each frame shows, in order
  int every = 0;           // steps between frames, recorded in the sidecar
  VideoOptions options;
};

// FILE.json for FILE.mp4.
std::string video_sidecar_path(const std::string& mp4_path);

// Encodes draw(step) for each of spec.steps into spec.path, hands each frame to `each` once it is queued
// (to save it as a PNG as well, or to count progress), and writes the video's sidecar: the first frame's
// (the transform is the same in every frame) with kind "video", fps, frames and every, and no step.
// Returns the number of frames. Throws RenderError (ffmpeg), InputError or RuntimeError (the disk).
int write_video(const VideoSpec& spec, const std::function<Frame(int step)>& draw,
                const std::function<void(const Frame& frame, int step)>& each = {});

}  // namespace polywall::render
