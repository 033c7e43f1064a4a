// RGBA to planar YUV 4:2:0 (BT.709, limited range), the layout H.264 encodes. Converting here, beside
// the renderer, takes the conversion off ffmpeg's serial path and sends 2.7x fewer bytes down the pipe.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

namespace polywall::render {

// Fills `out` with the Y plane (width x height), then Cb and Cr (width/2 x height/2 each); each chroma
// sample is the mean of a 2x2 block. width and height must be even.
void rgba_to_yuv420(const Image& image, std::vector<std::uint8_t>& out);

}  // namespace polywall::render
