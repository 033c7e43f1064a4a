// Text and axes over the GL image, with Cairo + Pango and the DejaVu fonts of fonts-dejavu-core only,
// so the same input gives the same pixels on every machine.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/gl_painter.h"
#include "render/style.h"

namespace polywall::render {

// A short text beside a point (a tracked robot's id), clear of a disc of `radius_px` around it.
struct PointLabel {
  std::string text;
  double x = 0, y = 0;  // pixels
  double radius_px = 0;
  Rgba colour = kTracked;  // the colour of what it names
};

// A vertical viridis bar from `lo` (bottom) to `hi` (top), ticked and labelled on its right.
struct ColourBar {
  PixelRect bar;  // the bar itself
  double lo = 0, hi = 1;
  std::string label;  // below it
};

struct PanelText {
  PixelRect panel;    // the whole panel
  Camera camera;      // its plot area and transform, for the frame, ticks and scale bar
  std::string title;  // top left, bold
  std::vector<PointLabel> labels;
  std::optional<ColourBar> colour_bar;
  // The title's size in font heights: below 1 only where a long title would otherwise run into the
  // scale bar of a narrow panel (render/grid.cpp).
  double title_size = 1.0;
  // False where the title needs the whole top band: a grid's panel whose row shows the same scale in
  // its other panels.
  bool scale_bar = true;
};

class Overlay {
 public:
  // Throws RenderError when the DejaVu fonts are missing.
  Overlay();
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Draws onto B, G, R, A bytes (Cairo ARGB32 on little-endian), width * 4 bytes a row.
  void draw(std::uint8_t* bgra, int width, int height, const std::vector<PanelText>& panels, double font_px);

  // The width in pixels of `panel`'s title at `size_px`, bold, as draw() lays it out.
  double title_width(const std::string& title, double size_px);
  // The room the scale bar takes at the top right of `camera`'s plot area: the bar and its label, from
  // the plot's right edge leftwards, in pixels.
  double scale_bar_width(const Camera& camera, double font_px);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace polywall::render
