// The sidecar JSON beside every image: how to go from world units to its pixels and back.
#include <nlohmann/json.hpp>

#include "render/render.h"
#include "store/output_file.h"

namespace polywall::render {

namespace {

nlohmann::json transform_json(const Camera& c) {
  return {
      {"scale", c.scale},
      {"x0", c.x0},
      {"y1", c.y1},
      {"left", c.left},
      {"top", c.top},
      {"width", c.width},
      {"height", c.height},
      {"pixel",
       "px = left + (x - x0) * scale, py = top + (y1 - y) * scale; pixel (i, j) spans [i, i+1) x [j, j+1)"}};
}

}  // namespace

std::string sidecar_path(const std::string& png_path) {
  const std::string ext = ".png";
  if (png_path.size() >= ext.size() && png_path.compare(png_path.size() - ext.size(), ext.size(), ext) == 0)
    return png_path.substr(0, png_path.size() - ext.size()) + ".json";
  return png_path + ".json";
}

std::string sidecar_json(const Frame& frame) {
  nlohmann::json j;
  j["scenario"] = frame.scenario;
  j["kind"] = frame.kind;
  j["width"] = frame.image.width;
  j["height"] = frame.image.height;
  nlohmann::json panels = nlohmann::json::array();
  for (const PanelInfo& p : frame.panels)
    panels.push_back({{"method", p.method}, {"step", p.step}, {"transform", transform_json(p.camera)}});
  if (!frame.panels.empty()) {
    j["method"] = frame.panels[0].method;
    j["step"] = frame.panels[0].step;
    j["transform"] = transform_json(frame.panels[0].camera);
  }
  j["panels"] = std::move(panels);
  return j.dump(2) + "\n";
}

void write_frame(const std::string& png_path, const Frame& frame, int compression) {
  write_png(png_path, frame.image, compression);
  write_file_atomic(sidecar_path(png_path), sidecar_json(frame));
}

}  // namespace polywall::render
