#include "render/gl_api.h"

#include <fmt/format.h>

namespace polywall::render {

GlApi load_gl_api(const GlContext& context) {
  GlApi gl;
#define POLYWALL_GL_LOAD(type, name)                          \
  gl.name = reinterpret_cast<type>(context.proc("gl" #name)); \
  if (!gl.name) throw RenderError(fmt::format("the GL driver lacks gl{}", #name));
  POLYWALL_GL_FUNCTIONS(POLYWALL_GL_LOAD)
#undef POLYWALL_GL_LOAD
  return gl;
}

}  // namespace polywall::render
