// Shader programs of the painter, compiled once per context.
#pragma once

#include "render/gl_api.h"

namespace polywall::render {

struct GlPrograms {
  GLuint disc = 0;  // instanced quads cut to anti-aliased discs with an optional outline ring
  GLuint line = 0;  // a geometry shader widens each segment into an anti-aliased quad
  GLuint flat = 0;  // one colour, for stencil polygon fills
};

// Throws RenderError with the driver's log when a shader does not compile or link.
GlPrograms compile_programs(const GlApi& gl);
void delete_programs(const GlApi& gl, const GlPrograms& p);

}  // namespace polywall::render
