// H.264 video through the ffmpeg command-line tool: raw yuv420p frames (converted from RGBA here) in on
// a pipe, an MP4 out (plays in browsers; +faststart puts the index first so it streams).
#pragma once

#include <memory>
#include <string>

#include "render/image.h"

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

}  // namespace polywall::render
