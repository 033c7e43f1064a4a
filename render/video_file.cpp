// write_video: frames drawn one by one, encoded through ffmpeg, and the video's own sidecar.
#include <nlohmann/json.hpp>

#include "render/render.h"
#include "render/video.h"
#include "store/output_file.h"

namespace polywall::render {

std::string video_sidecar_path(const std::string& mp4_path) {
  const std::string ext = ".mp4";
  if (mp4_path.size() >= ext.size() && mp4_path.compare(mp4_path.size() - ext.size(), ext.size(), ext) == 0)
    return mp4_path.substr(0, mp4_path.size() - ext.size()) + ".json";
  return mp4_path + ".json";
}

int write_video(const VideoSpec& spec, const std::function<Frame(int)>& draw,
                const std::function<void(const Frame&, int)>& each) {
  VideoEncoder encoder(spec.path, spec.width, spec.height, spec.options);
  nlohmann::json sidecar;
  for (int step : spec.steps) {
    const Frame frame = draw(step);
    if (sidecar.is_null()) sidecar = nlohmann::json::parse(sidecar_json(frame));
    encoder.add(frame.image);
    if (each) each(frame, step);
  }
  encoder.finish();
  // The transform is the same in every frame: the first frame's sidecar, without its step.
  sidecar["kind"] = "video";
  sidecar["fps"] = spec.options.fps;
  sidecar["frames"] = encoder.frames();
  sidecar["every"] = spec.every;
  sidecar.erase("step");
  for (auto& panel : sidecar["panels"]) panel.erase("step");
  write_file_atomic(video_sidecar_path(spec.path), sidecar.dump(2) + "\n");
  return encoder.frames();
}

}  // namespace polywall::render
